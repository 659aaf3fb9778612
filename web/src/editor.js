// The scene editor: CodeMirror 6 with `.rt` highlighting, line numbers, undo,
// search, and the library's diagnostics as lint markers (underlines at the
// field, a gutter mark on the line, the message and help on hover; F8 and
// Ctrl-Shift-M reach them from the keyboard); long lines wrap. Tab is left
// to move the focus on, so the page stays usable without a mouse.

import { minimalSetup } from 'codemirror';
import { EditorView, keymap, lineNumbers, highlightActiveLineGutter } from '@codemirror/view';
import { lintGutter, lintKeymap, setDiagnostics } from '@codemirror/lint';
import { rtLanguage } from './rt-language.js';

/** An editor in `parent` holding `text`; `onChange(text)` after each edit. */
export function createEditor(parent, text, onChange) {
  return new EditorView({
    parent,
    doc: text,
    extensions: [
      minimalSetup,
      lineNumbers(),
      highlightActiveLineGutter(),
      rtLanguage,
      lintGutter(),
      keymap.of(lintKeymap),
      EditorView.lineWrapping,
      EditorView.contentAttributes.of({ 'aria-label': 'Scene (.rt)' }),
      EditorView.updateListener.of((update) => {
        if (update.docChanged) onChange(update.state.doc.toString());
      }),
    ],
  });
}

/** The editor's text (line breaks as `\n`, as the library was given it). */
export function editorText(view) {
  return view.state.doc.toString();
}

/** Replaces the whole text. */
export function setEditorText(view, text) {
  view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
}

/**
 * Shows a report's diagnostics as markers. Their offsets (UTF-16, computed
 * by the library from its spans) were made for `text`; they are shown only
 * while the editor still holds that text.
 */
export function showDiagnostics(view, text, report) {
  if (editorText(view) !== text) return;
  const length = view.state.doc.length;
  const firstLineEnd = view.state.doc.line(1).to;
  const markers = report.diagnostics.map((diagnostic) => {
    const whole = diagnostic.line === 0;
    const from = whole ? 0 : Math.min(diagnostic.from, length);
    const to = whole ? firstLineEnd : Math.min(Math.max(diagnostic.to, from), length);
    return {
      from,
      to,
      severity: diagnostic.severity,
      source: 'minirt',
      message: describe(diagnostic),
    };
  });
  view.dispatch(setDiagnostics(view.state, markers));
}

/** The text of a marker: the message, its help and its notes, as the library words them. */
export function describe(diagnostic) {
  const lines = [diagnostic.message];
  if (diagnostic.help) lines.push(`help: ${diagnostic.help}`);
  for (const note of diagnostic.notes) lines.push(`note (line ${note.line}): ${note.message}`);
  return lines.join('\n');
}
