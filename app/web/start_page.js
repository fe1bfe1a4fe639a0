// start_page.js — the site's start page (docs/web.md): what index.html shows when it is opened with no
// query and no fragment. It lists the lecture's steps, the challenges and the examples from start.json
// (app/web/start_list.py writes it at build time, with a thumbnail for each), each a link that opens
// the explorer in that state (?lecture=N, ?challenge=NAME, ?preset=NAME), and offers "Open the explorer",
// which shows the explorer on the default scene without loading the page again.
//
//   shadelabStartPage.show(openExplorer)   builds the page over everything else; openExplorer() is
//                                          called (once) when the reader asks for the explorer
'use strict';
window.shadelabStartPage = (() => {
  const element = (tag, attributes, ...children) => {
    const node = document.createElement(tag);
    for (const [name, value] of Object.entries(attributes || {})) node.setAttribute(name, value);
    for (const child of children) node.append(child);
    return node;
  };

  // One card: the thumbnail and the words, all inside one link.
  function card(item, label, description) {
    const image = element('img', { src: item.thumbnail, width: '160', height: '120', alt: `The scene of “${item.title}”` });
    const text = element('span', { class: 'start-text' }, element('strong', {}, label));
    if (description) text.append(element('span', { class: 'start-description' }, description));
    return element('li', {}, element('a', { class: 'start-card', href: item.href }, image, text));
  }

  // `kind`: 'start-wide' (a picture beside a text) or 'start-small' (a picture above a name).
  function section(id, heading, intro, kind, items) {
    return element('section', { 'aria-labelledby': id }, element('h2', { id }, heading),
                   element('p', { class: 'start-intro' }, intro), element('ul', { class: `start-grid ${kind}` }, ...items));
  }

  function build(root, data) {
    const steps = data.steps.map((s) => card(s, `${s.number}. ${s.title}`, s.description));
    const challenges = data.challenges.map((c) => card(c, c.title, c.description));
    // An example goes by its file's name, as ?preset= names it, with its scene's name below.
    const examples = data.examples.map((e) => card(e, e.preset, e.title));
    root.append(
      section('start-lecture', data.title,
              'Each step opens the explorer on the step\u2019s scene with the Lecture window and its caption; ' +
              'Next and Previous (or PageDown and PageUp) walk through the lecture.', 'start-wide', steps),
      section('start-challenges', 'Challenges',
              'Each challenge opens challenge mode: match the target picture with the panel\u2019s controls.',
              'start-wide', challenges),
      section('start-examples', 'Examples', 'Each example opens in the explorer.', 'start-small', examples));
  }

  function show(openExplorer) {
    const root = document.getElementById('start');
    const open = element('button', { type: 'button', class: 'start-open' }, 'Open the explorer');
    root.append(element('header', {},
      element('h1', {}, 'shadelab'),
      element('p', {}, 'Lighting and shading in the browser: the Phong and Blinn-Phong models, flat, ' +
                       'Gouraud and Phong shading, and the microfacet models, with every control at hand.'),
      open));
    const list = element('div', { class: 'start-list' }, element('p', { class: 'start-intro' }, 'Loading the list\u2026'));
    root.append(list);
    root.hidden = false;
    document.body.classList.add('start-shown');
    open.addEventListener('click', () => {
      root.remove();
      document.body.classList.remove('start-shown');
      openExplorer();
    });
    open.focus();
    fetch('start.json')
      .then((response) => {
        if (!response.ok) throw new Error(`${response.status} ${response.statusText}`);
        return response.json();
      })
      .then((data) => {
        list.replaceChildren();
        build(list, data);
        document.title = `shadelab \u2014 ${data.title}`;  // the explorer names its scene there once it runs
      })
      .catch((error) => {
        list.replaceChildren(element('p', { class: 'start-error', role: 'alert' },
                                     `start.json could not be read (${error.message}); the explorer still opens.`));
      });
  }

  return { show };
})();
