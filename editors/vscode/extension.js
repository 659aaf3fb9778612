// The minirt extension: `.rt` files are the `minirt` language (the TextMate
// grammar in syntaxes/ colours them), and the language server `minirt lsp`
// gives everything else: errors as you type, hover docs, completion,
// definitions, rename, outline, color swatches, quick fixes, formatting.
// The server is the `minirt.server.path` setting (default `minirt` on
// PATH); changing the setting restarts it.
'use strict';

const vscode = require('vscode');
const { LanguageClient } = require('vscode-languageclient/node');
const { documentSelector, serverOptions } = require('./server-options');

let client = null;

async function start() {
  const setting = vscode.workspace.getConfiguration('minirt').get('server.path');
  const options = serverOptions(setting);
  client = new LanguageClient('minirt', 'minirt language server', options, { documentSelector });
  try {
    await client.start();
  } catch (error) {
    const command = options.run.command;
    vscode.window.showErrorMessage(
      `minirt: cannot start \`${command} lsp\` (${error.message}). Install minirt or set "minirt.server.path".`,
    );
  }
}

async function stop() {
  if (client) {
    const running = client;
    client = null;
    await running.stop().catch(() => undefined);
  }
}

async function activate(context) {
  context.subscriptions.push(
    vscode.workspace.onDidChangeConfiguration(async (event) => {
      if (event.affectsConfiguration('minirt.server.path')) {
        await stop();
        await start();
      }
    }),
  );
  await start();
}

function deactivate() {
  return stop();
}

module.exports = { activate, deactivate };
