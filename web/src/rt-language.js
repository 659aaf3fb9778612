// Syntax highlighting of `.rt` scenes for CodeMirror: a stream tokenizer
// (no grammar to build) that knows docs/format.md's lexical rules — one element
// per line, its identifier first, blank-separated fields, numbers and
// comma-joined vectors and colors, names and file paths, `#` comments at
// the start of a line or after a blank. What is right or wrong about a
// field is the library's to say (the lint markers); this only colours.

import { StreamLanguage } from '@codemirror/language';

/** The identifiers docs/format.md defines (and the older subject's aliases). */
export const IDENTIFIERS = new Set([
  'A', 'C', 'c', 'L', 'l', 'R', 'sp', 'pl', 'cy', 'co', 'tr', 'sq', 'mesh', 'M', 'MA', 'TF', 'TC', 'TUC', 'B',
]);

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?/;

/** The token at the stream's position, with the style of its kind. */
function token(stream, state) {
  if (stream.sol()) state.first = true;
  if (stream.eatSpace()) return null;
  const first = state.first;
  state.first = false;
  if (stream.peek() === '#') {
    stream.skipToEnd();
    return 'comment';
  }
  if (first) {
    stream.match(/^\S+/);
    return IDENTIFIERS.has(stream.current()) ? 'keyword' : 'invalid';
  }
  if (stream.eat(',')) return 'punctuation';
  if (stream.match(NUMBER) && (stream.eol() || /[\s,]/.test(stream.peek()))) return 'number';
  stream.match(/^[^\s,]*/);
  return /\.[A-Za-z0-9]+$/.test(stream.current()) ? 'string' : 'variableName';
}

/** The `.rt` language for CodeMirror. */
export const rtLanguage = StreamLanguage.define({
  name: 'rt',
  startState: () => ({ first: true }),
  token,
  languageData: { commentTokens: { line: '#' } },
});
