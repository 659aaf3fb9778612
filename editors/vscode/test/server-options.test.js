// The server the extension starts: `minirt lsp`, the command taken from the
// `minirt.server.path` setting (default `minirt` on PATH).
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const { documentSelector, serverCommand, serverOptions } = require('../server-options');

test('the default server is minirt on PATH, run as `minirt lsp`', () => {
  assert.equal(serverCommand(undefined), 'minirt');
  assert.equal(serverCommand('   '), 'minirt');
  assert.deepEqual(serverOptions(undefined).run, { command: 'minirt', args: ['lsp'] });
});

test('the setting names another binary', () => {
  const options = serverOptions(' /opt/minirt/bin/minirt ');
  assert.deepEqual(options.run, { command: '/opt/minirt/bin/minirt', args: ['lsp'] });
  assert.deepEqual(options.debug, options.run);
});

test('the server is for minirt documents on disk and unsaved', () => {
  assert.deepEqual(
    documentSelector.map((selector) => selector.scheme),
    ['file', 'untitled'],
  );
  assert.ok(documentSelector.every((selector) => selector.language === 'minirt'));
});

test('the manifest declares the language, grammar, setting and entry point', () => {
  const manifest = require('../package.json');
  assert.equal(manifest.main, './extension.js');
  assert.deepEqual(manifest.contributes.languages[0].extensions, ['.rt']);
  assert.equal(manifest.contributes.grammars[0].scopeName, 'source.minirt');
  assert.equal(manifest.contributes.configuration.properties['minirt.server.path'].default, 'minirt');
  assert.match(manifest.devDependencies['@vscode/vsce'], /^3\./);
});
