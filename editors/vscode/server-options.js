// How the extension starts the language server, apart from VS Code's API so
// that Node's test runner can check it: the `minirt.server.path` setting
// (default `minirt`, found on PATH) run as `minirt lsp`.
'use strict';

/** The default command: `minirt` on PATH. */
const DEFAULT_COMMAND = 'minirt';

/** The command a `minirt.server.path` setting names (blank or missing: the default). */
function serverCommand(setting) {
  return typeof setting === 'string' && setting.trim() !== '' ? setting.trim() : DEFAULT_COMMAND;
}

/** vscode-languageclient's server options for that command (stdio). */
function serverOptions(setting) {
  const command = serverCommand(setting);
  return { run: { command, args: ['lsp'] }, debug: { command, args: ['lsp'] } };
}

/** The documents the server is for: `.rt` scenes on disk and unsaved ones. */
const documentSelector = [
  { scheme: 'file', language: 'minirt' },
  { scheme: 'untitled', language: 'minirt' },
];

module.exports = { DEFAULT_COMMAND, documentSelector, serverCommand, serverOptions };
