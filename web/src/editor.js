// The scene editor: CodeMirror 6 with `.rt` highlighting, line numbers, undo,
// search, and the library's diagnostics as lint markers (underlines at the
// field, a gutter mark on the line, the message and help on hover; F8 and
// Ctrl-Shift-M reach them from the keyboard); long lines wrap. Tab is left
// to move the focus on, so the page stays usable without a mouse. Hovering
// a word shows its docs and typing offers completions (identifiers with
// their fields, names, file names): the library's answers, through the
// checker worker, the same as `minirt lsp` gives an editor.

import { minimalSetup } from 'codemirror';
import { EditorView, hoverTooltip, keymap, lineNumbers, highlightActiveLineGutter } from '@codemirror/view';
import { autocompletion } from '@codemirror/autocomplete';
import { lintGutter, lintKeymap, setDiagnostics } from '@codemirror/lint';
import { rtLanguage } from './rt-language.js';
import { renderMarkdown } from './markdown.js';

/** The hover tooltip of `help.hover(text, offset)` (a promise of {from, to, markdown} or null). */
function docsOnHover(help) {
  return hoverTooltip(async (view, offset) => {
    const text = view.state.doc.toString();
    const answer = await help.hover(text, offset);
    if (!answer || view.state.doc.toString() !== text) return null;
    return {
      pos: answer.from,
      end: answer.to,
      above: true,
      create: () => ({ dom: renderMarkdown(document, answer.markdown) }),
    };
  });
}

/** Completions from `help.complete(text, offset)` (a promise of a list). */
function completions(help) {
  return autocompletion({
    override: [
      async (context) => {
        const text = context.state.doc.toString();
        const items = await help.complete(text, context.pos);
        if (items.length === 0 || context.state.doc.toString() !== text) return null;
        const from = Math.min(...items.map((item) => item.from));
        return {
          from,
          to: context.pos,
          // Typing on within the word filters these options without asking again.
          validFor: /^[^\s,#]*$/,
          options: items.map((item) => ({
            label: item.label,
            type: item.kind,
            detail: item.detail,
            apply: item.apply,
            info: item.info ? () => renderMarkdown(document, item.info) : undefined,
          })),
        };
      },
    ],
  });
}

/**
 * An editor in `parent` holding `text`; `onChange(text)` after each edit;
 * `help` ({hover, complete}, optional) answers hovers and completions.
 */
export function createEditor(parent, text, onChange, help = null) {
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
      ...(help ? [docsOnHover(help), completions(help)] : []),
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
