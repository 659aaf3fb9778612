-- minirt's language server in Neovim 0.8 and later: `.rt` files get the
-- filetype `minirt`, and `vim.lsp.start` starts `minirt lsp` (or reuses the
-- running one). Put this in ~/.config/nvim/init.lua (or source it).
vim.filetype.add({ extension = { rt = "minirt" } })
vim.api.nvim_create_autocmd("FileType", {
  pattern = "minirt",
  callback = function(args)
    vim.lsp.start({
      name = "minirt",
      cmd = { "minirt", "lsp" },
      root_dir = vim.fs.dirname(vim.api.nvim_buf_get_name(args.buf)),
    })
  end,
})
