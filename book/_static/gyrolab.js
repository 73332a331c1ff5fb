// The built book's variant switches (gyrolab/present/switch.py): each task's picker is a <select> above one
// container per variant, pre-rendered when the book was built; choosing an option shows the matching container.
// Every switch of the same task on the page follows (the solution and the figure of a planet together).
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

  function variantsOf(select) {
    const root = select.closest(".gl-switch");
    return root ? Array.from(root.children).filter((el) => el.classList.contains("gl-variant")) : [];
  }

  function show(select, index) {
    select.selectedIndex = index;
    variantsOf(select).forEach((el, i) => el.classList.toggle("gl-variant-shown", i === index));
    const current = select.closest(".gl-switch-control").querySelector(".gl-switch-current b");
    if (current) current.textContent = select.options[index].text;
  }

  function start() {
    searchWithoutTeX();
    const selects = Array.from(document.querySelectorAll("select.gl-switch-select"));
    for (const select of selects) {
      select.closest(".gl-switch").classList.add("gl-switch-live");
      select.addEventListener("change", () => {
        const value = select.value;
        for (const other of selects) {
          if (other.dataset.task !== select.dataset.task) continue;
          const index = Array.from(other.options).findIndex((o) => o.value === value);
          if (index >= 0) show(other, index);
        }
      });
    }
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
