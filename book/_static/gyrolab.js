// The built book's variant switches (gyrolab/present/switch.py): each task's picker is a <select> above one
// container per variant, pre-rendered when the book was built; choosing an option shows the matching container.
// Every switch over the same set of variants on the page follows (the solution and the figure of a planet together,
// tasks 2.1 and 2.2), and the choice is remembered (startSwitches, below).
// Without this script, and in print, the page shows each picker's initial variant and names it.
// Also: sphinx-copybutton's and the search page's words in Ukrainian, and search results without TeX (below).
"use strict";
(function () {
  // The catalogue book/_locales/uk/LC_MESSAGES/sphinx.po, as Sphinx hands it to the browser (translations.js).
  const _ = (msgid) => (typeof Documentation !== "undefined" ? Documentation.gettext(msgid) : msgid);

  // sphinx-copybutton 0.5 keeps its words in a table without Ukrainian and picks the page's language when it
  // loads, just before this script (so it has fallen back to English): put the catalogue's words in its place,
  // before its buttons are made (on DOMContentLoaded), icons' titles included.
  function localiseCopyButton() {
    if (typeof messages !== "object" || typeof locale !== "string" || !messages[locale]) return;
    const words = {copy: _("Copy"), copy_to_clipboard: _("Copy to clipboard"), copy_success: _("Copied!"),
                   copy_failure: _("Failed to copy")};
    const english = Object.assign({}, messages[locale]);
    Object.assign(messages[locale], words);
    const retitle = (svg, key) => svg.replace(`<title>${english[key]}</title>`, `<title>${words[key]}</title>`);
    if (typeof iconCopy === "string") iconCopy = retitle(iconCopy, "copy_to_clipboard");
    if (typeof iconCheck === "string") iconCheck = retitle(iconCheck, "copy_success");
  }
  localiseCopyButton();

  // Sphinx's search page shows a few lines of each page found, read from the page's HTML before MathJax has
  // typeset it: the formulas would show as raw TeX. They are left out (an ellipsis stands for each), and so are
  // code inputs and the page's frame around the text (its buttons, print-only contents, footer), before Sphinx
  // cuts the lines out.
  const NOT_TEXT = ".bd-header-article, #jb-print-docs-body, .prev-next-area, .bd-footer-article, div.cell_input";
  function searchWithoutTeX() {
    if (typeof Search !== "object" || typeof Search.htmlToText !== "function") return;
    const htmlToText = Search.htmlToText;
    Search.htmlToText = (htmlString, anchor) => {
      const doc = new DOMParser().parseFromString(htmlString, "text/html");
      doc.querySelectorAll(NOT_TEXT).forEach((el) => el.remove());
      doc.querySelectorAll(".math, mjx-container").forEach((el) => el.replaceWith(" … "));
      return htmlToText(doc.documentElement.outerHTML, anchor).replace(/\s+/g, " ");
    };
  }

  // Keyboard and screen-reader access (WCAG 2.1; tests/browser/test_accessibility.py runs axe-core on every page).
  // A formula wider than its place scrolls sideways in its own box (gyrolab.css): a reader without a mouse must be
  // able to reach it, so a formula that really overflows becomes one stop of the tab order and says what it is;
  // every other formula is no scroll box at all (MathJax's hidden copy for screen readers makes a box's scroll width a
  // few pixels larger than what shows: without this, axe-core counts hundreds of unreachable scroll boxes).
  const WIDE = "span.math, mjx-container[display='true']";
  function markWideFormulas(root, all, own) {
    // Reads and writes in separate passes: a write between two reads makes the browser lay the whole page out again
    // for the second read, and chapter 2's 447 shown formulas once cost 447 layouts (3 s of the page's first view).
    // Only what the browser has laid out is read, unless ``all``: reading a box in a section it has left out for now
    // (gyrolab.css, content-visibility) makes it lay that section out at once (chapter 2: ~1 s of its first view).
    const boxes = [];
    for (const box of (root || document).querySelectorAll(WIDE)) {
      if (box.matches("span.math mjx-container")) continue; // the span around it is the box
      const math = box.querySelector("mjx-math");
      // not typeset, or hidden (another variant): measured when shown; not laid out yet: measured later (typesetting)
      if (!math || !(all ? box.offsetParent : laidOut(box)) || (own && !own(box))) continue;
      boxes.push([box, math]);
    }
    boxes.forEach(([box]) => box.classList.remove("gl-fits")); // measured as a scroll box, as it is when too wide
    const wide = boxes.map(([box, math]) => math.getBoundingClientRect().width > box.clientWidth + 1);
    boxes.forEach(([box], k) => {
      box.classList.toggle("gl-fits", !wide[k]);
      if (wide[k]) {
        box.tabIndex = 0;
        box.setAttribute("role", "group");
        box.setAttribute("aria-label", "формула ширша за сторінку: гортайте стрілками");
      } else if (box.getAttribute("role") === "group") {
        box.removeAttribute("tabindex");
        box.removeAttribute("role");
        box.removeAttribute("aria-label");
      }
    });
  }
  // Whether the browser has laid ``el`` out: false for a hidden variant's, and for what lies in a section left out
  // for now (a browser that cannot say lays everything out: true).
  const laidOut = (el) => !el.checkVisibility || el.checkVisibility({ contentVisibilityAuto: true });

  // The theme's buttons: the search button says «Пошук» but shows «Пошук Ctrl+K» (its name is then its text); the
  // colour-mode button's icons carry titles of their own («Світлі», «Темні») that axe-core reads as the button's text
  // beside its name «Кольори сторінки» (the icons are hidden from assistive technology and lose their titles; the
  // button keeps its name and tooltip). Font Awesome draws the icons after this script runs: hence the observer.
  function labelThemeButtons() {
    document.querySelectorAll("button.search-button-field[aria-label]").forEach((b) => b.removeAttribute("aria-label"));
    document.querySelectorAll(".theme-switch-button svg, .theme-switch-button i").forEach((icon) => {
      if (icon.getAttribute("aria-hidden") === "true" && !icon.querySelector("title")) return;
      icon.setAttribute("aria-hidden", "true");
      icon.removeAttribute("aria-labelledby");
      icon.removeAttribute("title");
      icon.querySelectorAll("title").forEach((title) => title.remove());
    });
  }

  // MathJax typesets what the reader can see, and first what is on the screen. A page's hidden variants hold most of
  // its formulas (chapter 2: 1 203 of 1 698, chapter 3: 947 of 1 198): a variant's formulas are typeset when it is
  // first shown. Of the others, the page's first view typesets those of the sections the browser has laid out
  // (gyrolab.css, content-visibility: chapter 2 at 1366×768, 48 of its 495): its `load` came 2,1-2,8 s after the
  // navigation began when all 495 were typeset first, and 0,85-1,02 s now (README, Tests); then the rest, a few at a
  // time (queue, below), the section the reader comes to first, a variant the reader chooses before that, and at once
  // before printing (typesetBeforePrinting). Each section is measured once typeset (markWideFormulas,
  // shadeScrollBoxes). MathJax.startup.promise keeps meaning "everything shown is typeset" (the
  // print script and the tests wait on it): MathJax's pageReady (configured here, before MathJax loads) typesets the
  // first view and chains the rest on that promise, as MathJax's documentation advises for every later typesetting.
  const HIDDEN = "div.gl-switch div.gl-variant:not(.gl-variant-shown)";
  const SECTIONS = "article.bd-article section section"; // the sections the browser lays out as the reader comes near
  const shownMath = (root) => Array.from(root.querySelectorAll(".math")).filter((m) => !m.closest(HIDDEN));
  const untypeset = (math) => !math.querySelector("mjx-container");
  let typesetting = false; // MathJax's pageReady has begun
  function typesetWhatShows() {
    const config = window.MathJax;
    if (!config || typeof config !== "object" || config.startup && config.startup.pageReady) return;
    config.startup = Object.assign({}, config.startup, {
      pageReady: () => {
        typesetting = true;
        const first = MathJax.typesetPromise(shownMath(document).filter(laidOut)).then(() => {
          performance.mark("gyrolab: first view typeset");
        });
        typesetLater(Array.from(document.querySelectorAll(SECTIONS)), false, first);
        return first;
      },
    });
  }
  typesetWhatShows();

  // The roots (sections, switches) whose shown formulas wait to be typeset and measured, the reader's first; at most
  // SLICE formulas at a time, then the browser's other work (the reader's input, a frame) before the next task. Not
  // in the browser's idle periods (requestIdleCallback): a busy machine has few, and chapter 2's rest then took 11,7 s
  // in CI instead of 6,1 s for all at once. ``drained``: the promise that the queue is empty, while it is not.
  const queue = [];
  const SLICE = 24;
  let drained = null;
  // (after: what the queue waits for, MathJax.startup.promise unless given)
  function typesetLater(roots, first, after) {
    const mj = window.MathJax;
    if (!mj || !mj.startup || !mj.startup.promise) return Promise.resolve(); // no MathJax: nothing to typeset
    for (const root of roots) {
      const k = queue.indexOf(root);
      if (k >= 0) queue.splice(k, 1);
    }
    if (first) queue.unshift(...roots);
    else queue.push(...roots);
    if (!drained) {
      drained = (after || mj.startup.promise).then(drain);
      mj.startup.promise = drained;
    }
    return drained;
  }
  function drain() {
    return new Promise((done, failed) => {
      const next = () => {
        const root = queue.shift();
        if (!root) {
          drained = null;
          done();
          return;
        }
        // a section's own formulas (those of a section inside it are that section's), a switch's all
        const own = (m) => !root.matches(SECTIONS) || m.closest(SECTIONS) === root;
        const pending = shownMath(root).filter((m) => own(m) && untypeset(m));
        if (pending.length > SLICE) queue.unshift(root); // the rest of it next
        const slice = pending.slice(0, SLICE);
        const sliced = new Set(slice);
        (slice.length ? MathJax.typesetPromise(slice) : Promise.resolve()).then(() => {
          // what is typeset is measured at once (a switch's, or a resize's, all of the root's own); its tables once
          // all their formulas are
          markWideFormulas(root, true, slice.length ? (box) => sliced.has(box.closest(".math")) : own);
          if (pending.length <= SLICE) shadeScrollBoxes(root, true, own);
          setTimeout(next, 0);
        }, failed);
      };
      next();
    });
  }
  // Printing cannot wait: what is still TeX is typeset at once (MathJax.typeset: the TeX extensions the book uses
  // are loaded with MathJax, _config.yml, so that nothing is fetched meanwhile).
  function typesetBeforePrinting() {
    const pending = shownMath(document).filter(untypeset);
    if (pending.length && window.MathJax && MathJax.typeset) MathJax.typeset(pending);
    markWideFormulas(document, true);
  }

  function variantsOf(select) {
    const root = select.closest(".gl-switch");
    return root ? Array.from(root.children).filter((el) => el.classList.contains("gl-variant")) : [];
  }

  function show(select, index) {
    select.selectedIndex = index;
    const control = select.closest(".gl-switch-control");
    if (!control) return; // the page's «Мій варіант» select: no variants of its own
    variantsOf(select).forEach((el, i) => el.classList.toggle("gl-variant-shown", i === index));
    const current = control.querySelector(".gl-switch-current b");
    if (current) current.textContent = select.options[index].text;
    // (before MathJax's pageReady, it takes what shows by then)
    if (typesetting) typesetLater([select.closest(".gl-switch")], true);
  }

  // The reader's variant follows the reader. Switches over the same set of variants (data-set: the same variants
  // under the same names, gyrolab/present/switch.py's variant_set — tasks 2.1 and 2.2) move together; the choice
  // is kept in the page's address (?2.1=3, named by the set's first task on the page: a link shares it, a reload
  // keeps it) and in the browser's storage, per set (a later visit, another page over the same set). A page whose
  // tasks share a set gets a «Мій варіант» control under its title. A slider figure's positions are no variant.
  const STORE = "gyrolab.variant.";
  function remembered(set) {
    try { return localStorage.getItem(STORE + set); } catch (e) { return null; } // storage off: the address only
  }
  function remember(set, value) {
    try { localStorage.setItem(STORE + set, value); } catch (e) { /* storage off: the address only */ }
  }

  function variantSets(selects) {
    const sets = new Map();
    for (const select of selects) {
      const set = select.dataset.set || `task-${select.dataset.task}`;
      if (!sets.has(set)) sets.set(set, {set, selects: [], tasks: [], kept: !select.dataset.task.startsWith("figure:")});
      const group = sets.get(set);
      group.selects.push(select);
      if (!group.tasks.includes(select.dataset.task)) group.tasks.push(select.dataset.task);
    }
    return Array.from(sets.values());
  }

  function choose(group, value) {
    for (const select of group.selects) {
      const index = Array.from(select.options).findIndex((o) => o.value === value);
      if (index >= 0) show(select, index);
    }
  }

  function keepInAddress(group, value) {
    const url = new URL(window.location.href);
    group.tasks.forEach((task) => url.searchParams.delete(task));
    url.searchParams.set(group.tasks[0], value);
    window.history.replaceState(window.history.state, "", url.toString());
  }

  function myVariantControl(groups) {
    const shared = groups.filter((g) => g.kept && g.tasks.length > 1 && g.selects[0].options.length > 1);
    const title = document.querySelector("main article h1");
    if (!shared.length || !title) return;
    const box = document.createElement("div");
    box.className = "gl-my-variant";
    box.setAttribute("role", "group");
    box.setAttribute("aria-labelledby", "gl-my-variant-title");
    const head = document.createElement("p");
    head.id = "gl-my-variant-title";
    head.innerHTML = "<b>Мій варіант</b> — обраний тут варіант показують усі задачі сторінки з тими самими варіантами " +
      "(його пам’ятають адреса сторінки й браузер):";
    box.appendChild(head);
    for (const group of shared) {
      const label = document.createElement("label");
      label.className = "gl-my-variant-label";
      label.append(`Задачі ${group.tasks.join(", ")}: `);
      const select = group.selects[0].cloneNode(true);
      select.className = "gl-my-variant-select";
      select.removeAttribute("aria-label");
      select.removeAttribute("id");
      label.appendChild(select);
      box.appendChild(label);
      group.selects.push(select);
      select.addEventListener("change", () => picked(group, select.value));
    }
    title.insertAdjacentElement("afterend", box);
  }

  function picked(group, value) {
    choose(group, value);
    if (!group.kept) return;
    remember(group.set, value);
    keepInAddress(group, value);
  }

  function startSwitches() {
    const selects = Array.from(document.querySelectorAll("select.gl-switch-select"));
    selects.forEach((select) => select.closest(".gl-switch").classList.add("gl-switch-live"));
    const groups = variantSets(selects);
    const address = new URL(window.location.href).searchParams;
    for (const group of groups) {
      for (const select of group.selects) select.addEventListener("change", () => picked(group, select.value));
      if (!group.kept) continue;
      const asked = group.tasks.map((task) => address.get(task)).find((v) => v !== null);
      const value = asked !== undefined ? asked : remembered(group.set);
      if (value !== null && Array.from(group.selects[0].options).some((o) => o.value === value)) choose(group, value);
    }
    myVariantControl(groups);
    for (const group of groups) choose(group, group.selects[0].value); // the «Мій варіант» select too
  }

  // A long page (more than LONG screens) gets «↑ На початок розділу» at the end of each of its sections (h2): back
  // to the chapter's title without scrolling through it. Not in print (gyrolab.css).
  const LONG = 4;
  function linksToTheTop() {
    const title = document.querySelector("main article h1");
    const top = title && title.closest("section[id]");
    if (!top || document.documentElement.scrollHeight < LONG * window.innerHeight) return;
    for (const section of top.querySelectorAll(":scope > section[id]")) {
      const back = document.createElement("p");
      back.className = "gl-to-top";
      back.innerHTML = `<a href="#${top.id}">↑ На початок розділу</a>`;
      section.appendChild(back);
    }
  }

  // A phone is a first-class reader. A table wider than its column scrolls in its own box (the theme's, or the
  // output's): the box shows a shadow at the edge where more of it lies, and the table's caption stands above the box,
  // staying put while the table scrolls (the caption itself stays in the table for screen readers, unseen).
  const SCROLL_BOXES = "div.pst-scrollable-table-container, div.output.text_html";
  function shadeScrollBoxes(root, all, own) {
    // (what is read, before what is written: as markWideFormulas, and only what is laid out unless ``all``)
    const boxes = Array.from((root || document).querySelectorAll(SCROLL_BOXES)).filter(
      (box) => box.querySelector("table") && (all ? box.offsetParent : laidOut(box)) && (!own || own(box))
    );
    const wide = boxes.map((box) => box.scrollWidth > box.clientWidth + 1);
    boxes.forEach((box, k) => {
      box.classList.toggle("gl-scrolls", wide[k]);
      if (!wide[k]) return;
      const shade = () => {
        box.classList.toggle("gl-more-left", box.scrollLeft > 1);
        box.classList.toggle("gl-more-right", box.scrollLeft + box.clientWidth < box.scrollWidth - 1);
      };
      if (!box.dataset.glShaded) {
        box.dataset.glShaded = "1";
        box.addEventListener("scroll", shade, { passive: true });
        const caption = box.querySelector("table > caption");
        if (caption && !caption.classList.contains("gl-unseen")) {
          const above = document.createElement("p");
          above.className = "gl-table-caption";
          above.setAttribute("aria-hidden", "true");
          above.innerHTML = caption.innerHTML;
          box.insertAdjacentElement("beforebegin", above);
          caption.classList.add("gl-unseen");
        }
      }
      shade();
    });
  }

  // Every figure opens full size on a tap (or a click): the picture at its own pixels in a dialog that scrolls both
  // ways, closed by its button, Esc or a tap outside the picture.
  function enlargeableFigures() {
    const dialog = document.createElement("dialog");
    dialog.className = "gl-zoom";
    dialog.setAttribute("aria-label", "Рисунок у повному розмірі");
    dialog.innerHTML = '<button type="button" class="gl-zoom-close">Закрити</button>';
    document.body.appendChild(dialog);
    // the picture is put in when the dialog opens and taken out when it closes: no image without a source stays
    dialog.addEventListener("close", () => dialog.querySelectorAll("img").forEach((img) => img.remove()));
    dialog.querySelector("button").addEventListener("click", () => dialog.close());
    dialog.addEventListener("click", (e) => { if (e.target === dialog) dialog.close(); });
    for (const img of document.querySelectorAll("main article img")) {
      if (img.closest(".gl-anim")) continue;
      img.classList.add("gl-enlargeable");
      // Sphinx links a scaled image to its file: the tap opens the dialog instead of leaving the page
      img.addEventListener("click", (e) => {
        e.preventDefault();
        const big = document.createElement("img");
        big.src = img.currentSrc || img.src;
        big.alt = img.alt;
        dialog.appendChild(big);
        dialog.showModal();
      });
    }
  }

  // The reader's place survives a reload and a way back. The sections below the screen are laid out only when the
  // reader comes near them (gyrolab.css), so until then the height above a place is an estimate, and the browser's
  // own restoring of the scroll offset would land pages away. The place is kept instead as the block at the top of
  // the window (its path of children from <main>) and how far it was scrolled past; it is restored when the page is
  // reloaded or come back to, and held there while the page settles, unless the reader moves meanwhile.
  // (the window's top line, under the article's sticky header: what stays put, sticky or fixed, is no place)
  const PLACE = "gyrolab-place " + location.pathname;
  const TOP_LINE = 1;
  function keepThePlace() {
    const main = document.querySelector("main");
    if (!main) return;
    const path = [];
    let node = main;
    // (a formula is one block: what MathJax puts inside it is not there yet when the place is restored)
    for (let depth = 0; depth < 16 && !node.matches(".math, mjx-container"); depth++) {
      const children = Array.from(node.children);
      const k = children.findIndex((c) => {
        const r = c.getBoundingClientRect();
        if (!(r.height > 0 && r.top <= TOP_LINE && r.bottom > TOP_LINE)) return false;
        const position = getComputedStyle(c).position;
        return position !== "sticky" && position !== "fixed";
      });
      if (k < 0) break;
      path.push(k);
      node = children[k];
    }
    try {
      sessionStorage.setItem(PLACE, JSON.stringify({ path, past: TOP_LINE - node.getBoundingClientRect().top }));
    } catch (e) {} // no storage (a private window, a full one): the browser's own restoring, as without this script
  }
  function keptPlace() {
    try {
      const place = JSON.parse(sessionStorage.getItem(PLACE) || "null");
      return place && Array.isArray(place.path) ? place : null;
    } catch (e) {
      return null;
    }
  }
  function goBackTo(place) {
    const main = document.querySelector("main");
    if (!main) return;
    let node = main;
    for (const k of place.path) {
      if (!node.children[k]) break;
      node = node.children[k];
    }
    window.scrollBy(0, node.getBoundingClientRect().top - TOP_LINE + (Number(place.past) || 0));
  }
  function placeKeeping(typeset) {
    if (!("scrollRestoration" in history)) return;
    history.scrollRestoration = "manual";
    let saving = null;
    window.addEventListener("scroll", () => {
      clearTimeout(saving);
      saving = setTimeout(keepThePlace, 200);
    }, { passive: true });
    window.addEventListener("pagehide", keepThePlace);
    const navigation = performance.getEntriesByType && performance.getEntriesByType("navigation")[0];
    if (!navigation || (navigation.type !== "reload" && navigation.type !== "back_forward")) return;
    const place = keptPlace();
    if (!place) return;
    goBackTo(place);
    let moved = false; // by the reader: a wheel, a key, a touch, a click
    for (const type of ["wheel", "keydown", "touchstart", "pointerdown"])
      window.addEventListener(type, () => { moved = true; }, { once: true, passive: true });
    // held there while what is above changes its height (the formulas set and measured, the figures loaded, the
    // sections near the window laid out): every frame from now until 2 s after MathJax is done (everything shown
    // typeset and measured, which on a busy machine comes seconds after the first view), 30 s at most, unless the
    // reader moves
    let until = performance.now() + 30000;
    const hold = () => {
      if (moved || performance.now() > until) return;
      goBackTo(place);
      requestAnimationFrame(hold);
    };
    requestAnimationFrame(hold);
    (typeset || Promise.resolve()).then(() => { until = Math.min(until, performance.now() + 2000); });
  }

  function start() {
    searchWithoutTeX();
    labelThemeButtons();
    for (const button of document.querySelectorAll(".theme-switch-button"))
      new MutationObserver(labelThemeButtons).observe(button, { childList: true, subtree: true });
    // the first view measured once it is typeset; the rest as MathJax reaches it (drain), again after a resize;
    // whoever waits for MathJax from now on (MathJax.startup.promise) waits for the rest too
    const firstView = window.MathJax && MathJax.startup && MathJax.startup.promise;
    if (firstView) {
      firstView.then(() => { markWideFormulas(); shadeScrollBoxes(); });
      MathJax.startup.promise = firstView.then(() => drained);
    }
    let resized = null;
    window.addEventListener("resize", () => {
      clearTimeout(resized);
      resized = setTimeout(() => {
        markWideFormulas();
        shadeScrollBoxes();
        if (typesetting) typesetLater(Array.from(document.querySelectorAll(SECTIONS)), false);
      }, 200);
    });
    // the section the reader comes to is the next one typeset, if MathJax has not reached it yet
    document.addEventListener("contentvisibilityautostatechange", (e) => {
      if (!e.skipped && queue.includes(e.target)) typesetLater([e.target], true);
    }, true);
    window.addEventListener("beforeprint", typesetBeforePrinting);
    startSwitches();
    linksToTheTop();
    enlargeableFigures();
    shadeScrollBoxes();
    document.addEventListener("change", (e) => {
      if (e.target.matches && e.target.matches("select")) setTimeout(shadeScrollBoxes, 0); // another variant shown
    });
    // last: the place is a path of children, through the links and boxes added above; held until MathJax is done
    placeKeeping(window.MathJax && MathJax.startup && MathJax.startup.promise);
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
