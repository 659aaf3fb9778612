-- minirt's language server in Neovim 0.7 (Debian 12's): `.rt` files get the
-- filetype `minirt`, and the first one opened starts `minirt lsp`, which
-- every later one shares. Put this in ~/.config/nvim/init.lua (or source it).
vim.api.nvim_create_autocmd({ "BufRead", "BufNewFile" }, { pattern = "*.rt", command = "setfiletype minirt" })
local minirt_client = nil
vim.api.nvim_create_autocmd("FileType", {
  pattern = "minirt",
  callback = function(args)
    if minirt_client == nil or vim.lsp.client_is_stopped(minirt_client) then
      minirt_client = vim.lsp.start_client({
        name = "minirt",
        cmd = { "minirt", "lsp" },
        root_dir = vim.fn.fnamemodify(vim.api.nvim_buf_get_name(args.buf), ":p:h"),
      })
    end
    if minirt_client then
      vim.lsp.buf_attach_client(args.buf, minirt_client)
    end
  end,
})
