#!/usr/bin/env bash
# Packages the VS Code extension (editors/vscode/) into
# editors/vscode/minirt.vsix: installs its npm packages from the committed
# package-lock.json (`npm ci`: vscode-languageclient, and @vscode/vsce to
# package), runs its tests, then packages offline (vsce needs no network).
# Install the result with `code --install-extension editors/vscode/minirt.vsix`.
set -euo pipefail
cd "$(dirname "$0")/../editors/vscode"

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "build-vscode: node and npm not found: install Node.js 20 or later first" >&2
    exit 1
fi
major="$(node -p 'process.versions.node.split(".")[0]')"
if [ "$major" -lt 20 ]; then
    echo "build-vscode: @vscode/vsce 3 needs Node.js 20 or later (this is $(node --version))" >&2
    exit 1
fi
npm ci --no-audit --no-fund
npm test
rm -f minirt.vsix
npm_config_offline=true npx --no-install vsce package --allow-missing-repository --out minirt.vsix
# The package holds the extension, its grammar and its language client.
listing="$(python3 -c 'import sys, zipfile; print("\n".join(zipfile.ZipFile(sys.argv[1]).namelist()))' minirt.vsix)"
for wanted in extension/package.json extension/extension.js extension/server-options.js \
    extension/syntaxes/minirt.tmLanguage.json extension/language-configuration.json \
    extension/node_modules/vscode-languageclient/node.js; do
    if ! grep -qx "$wanted" <<<"$listing"; then
        echo "build-vscode: $wanted is missing from minirt.vsix" >&2
        exit 1
    fi
done
if grep -q '^extension/test/' <<<"$listing"; then
    echo "build-vscode: the tests were packaged" >&2
    exit 1
fi
echo "build-vscode: built editors/vscode/minirt.vsix ($(wc -c <minirt.vsix) bytes)"
