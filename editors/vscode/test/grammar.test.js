// The TextMate grammar's rules on scene lines, with JavaScript's regular
// expressions (the grammar uses only what they share with Oniguruma):
// identifiers at a line's start, vectors, numbers and names after blanks,
// and `#` comments only at a line's start or after a blank, as minirt reads them.
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const path = require('node:path');
const grammar = require('../syntaxes/minirt.tmLanguage.json');

const rule = (name) => new RegExp(grammar.repository[name].match ?? grammar.repository[name].begin, 'g');

/** The scopes the element rule gives the fields of `line` (after its identifier). */
function tokens(line) {
  const begin = new RegExp(grammar.repository.element.begin).exec(line);
  if (!begin) return null;
  const found = [[begin[1], 'keyword']];
  let offset = begin[0].length;
  while (offset < line.length) {
    let best = null;
    for (const name of ['comment', 'triple', 'number', 'word']) {
      const pattern = new RegExp(grammar.repository[name].match, 'g');
      pattern.lastIndex = offset;
      const match = pattern.exec(line);
      if (match && (!best || match.index < best.match.index)) best = { name, match };
    }
    if (!best) break;
    found.push([best.match[0], best.name]);
    offset = best.match.index + best.match[0].length;
  }
  return found;
}

test('a line is its identifier, vectors, numbers, names and a trailing comment', () => {
  assert.deepEqual(tokens('sp 0,1,-2.5 2 230,60,60 shiny # red'), [
    ['sp', 'keyword'],
    ['0,1,-2.5', 'triple'],
    ['2', 'number'],
    ['230,60,60', 'triple'],
    ['shiny', 'word'],
    ['# red', 'comment'],
  ]);
  assert.deepEqual(tokens('TF earth textures/earth.jpg 10'), [
    ['TF', 'keyword'],
    ['earth', 'word'],
    ['textures/earth.jpg', 'word'],
    ['10', 'number'],
  ]);
});

test('a # inside a field is not a comment, and unknown identifiers are not keywords', () => {
  assert.deepEqual(tokens('M a#b 1,2,3 0'), [
    ['M', 'keyword'],
    ['a#b', 'word'],
    ['1,2,3', 'triple'],
    ['0', 'number'],
  ]);
  assert.equal(tokens('sph 0,0,0 1 9,9,9'), null);
  assert.equal(tokens('spx 1'), null);
  assert.ok(rule('comment').test('   # a comment line'));
});

test('every identifier of the element tables in docs/format.md is a keyword', () => {
  // The tables are generated from the element docs the parser names fields from.
  const docs = fs.readFileSync(path.join(__dirname, '..', '..', '..', 'docs', 'format.md'), 'utf8');
  const identifiers = [...docs.matchAll(/^\| `([A-Za-z]+)[ `]/gm)].map((match) => match[1]);
  assert.ok(identifiers.length >= 22, identifiers.join(' '));
  for (const identifier of identifiers) {
    assert.equal(tokens(`${identifier} 1`)?.[0]?.[0], identifier, identifier);
  }
});
