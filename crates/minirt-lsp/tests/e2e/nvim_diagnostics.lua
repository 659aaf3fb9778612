-- Run by test_neovim.py in `nvim --headless` after the set-up of
-- editors/neovim/: waits for the diagnostics of the file being edited,
-- writes them to $MINIRT_NVIM_OUT one a line (line, byte column,
-- severity, code, first line of the message, all 0-based as Neovim keeps
-- them), asks for a hover, and quits.
local out = os.getenv("MINIRT_NVIM_OUT")
local buffer = vim.api.nvim_get_current_buf()
local got = vim.wait(15000, function()
  return #vim.diagnostic.get(buffer) > 0
end, 50)
local lines = {}
if not got then
  table.insert(lines, "no diagnostics")
end
for _, d in ipairs(vim.diagnostic.get(buffer)) do
  local message = vim.split(d.message, "\n")[1]
  table.insert(lines, string.format("%d\t%d\t%d\t%s\t%s", d.lnum, d.col, d.severity, tostring(d.code), message))
end
-- A hover on line 1's identifier, through the client's request.
local params = { textDocument = { uri = vim.uri_from_bufnr(buffer) }, position = { line = 0, character = 0 } }
local replies = vim.lsp.buf_request_sync(buffer, "textDocument/hover", params, 10000) or {}
for _, reply in pairs(replies) do
  if reply.result and reply.result.contents then
    table.insert(lines, "hover\t" .. vim.split(reply.result.contents.value, "\n")[1])
  end
end
vim.fn.writefile(lines, out)
vim.cmd("qall!")
