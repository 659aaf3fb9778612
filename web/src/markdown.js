// The little Markdown the library's hovers and completion docs are written
// in (minirt-editor's markdown.rs: the same text `minirt lsp` sends an
// editor): paragraphs, `- ` lists, ``` fenced blocks, `code` and **bold**.
// `parseMarkdown` gives a plain tree (tested in Node); `renderMarkdown`
// builds DOM nodes from it with textContent only, never HTML.

/** The inline parts of one line: [{text, code?, bold?}]. */
export function parseInline(line) {
  const parts = [];
  let bold = false;
  let rest = line;
  while (rest.length > 0) {
    const tick = rest.indexOf('`');
    const star = rest.indexOf('**');
    if (tick === -1 && star === -1) {
      parts.push({ text: rest, bold });
      break;
    }
    if (star !== -1 && (tick === -1 || star < tick)) {
      if (star > 0) parts.push({ text: rest.slice(0, star), bold });
      bold = !bold;
      rest = rest.slice(star + 2);
      continue;
    }
    const end = rest.indexOf('`', tick + 1);
    if (end === -1) {
      parts.push({ text: rest, bold });
      break;
    }
    if (tick > 0) parts.push({ text: rest.slice(0, tick), bold });
    parts.push({ text: rest.slice(tick + 1, end), bold, code: true });
    rest = rest.slice(end + 1);
  }
  return parts;
}

/** The blocks of `markdown`: [{type: 'p'|'pre'|'ul', lines | items}]. */
export function parseMarkdown(markdown) {
  const blocks = [];
  const lines = markdown.split('\n');
  for (let index = 0; index < lines.length; index += 1) {
    const line = lines[index];
    if (line.startsWith('```')) {
      const code = [];
      for (index += 1; index < lines.length && !lines[index].startsWith('```'); index += 1) code.push(lines[index]);
      blocks.push({ type: 'pre', text: code.join('\n') });
    } else if (line.startsWith('- ')) {
      const last = blocks.at(-1);
      const item = parseInline(line.slice(2));
      if (last?.type === 'ul' && !last.closed) last.items.push(item);
      else blocks.push({ type: 'ul', items: [item] });
    } else if (line.trim() === '') {
      const last = blocks.at(-1);
      if (last) last.closed = true;
    } else {
      const last = blocks.at(-1);
      if (last?.type === 'p' && !last.closed) last.lines.push(parseInline(line));
      else blocks.push({ type: 'p', lines: [parseInline(line)] });
    }
  }
  return blocks.map(({ closed, ...block }) => block);
}

function inlineNodes(document, parts) {
  return parts.map((part) => {
    let node = document.createTextNode(part.text);
    if (part.code) {
      const code = document.createElement('code');
      code.append(node);
      node = code;
    }
    if (part.bold) {
      const strong = document.createElement('strong');
      strong.append(node);
      node = strong;
    }
    return node;
  });
}

/** A <div class="rt-docs"> showing `markdown`. */
export function renderMarkdown(document, markdown) {
  const root = document.createElement('div');
  root.className = 'rt-docs';
  for (const block of parseMarkdown(markdown)) {
    if (block.type === 'pre') {
      const pre = document.createElement('pre');
      pre.textContent = block.text;
      root.append(pre);
    } else if (block.type === 'ul') {
      const list = document.createElement('ul');
      for (const item of block.items) {
        const entry = document.createElement('li');
        entry.append(...inlineNodes(document, item));
        list.append(entry);
      }
      root.append(list);
    } else {
      const paragraph = document.createElement('p');
      block.lines.forEach((line, index) => {
        if (index > 0) paragraph.append(document.createElement('br'));
        paragraph.append(...inlineNodes(document, line));
      });
      root.append(paragraph);
    }
  }
  return root;
}
