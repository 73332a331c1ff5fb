// The built book's variant switches (gyrolab/present/switch.py): each task's picker is a <select> above one
// container per variant, pre-rendered when the book was built; choosing an option shows the matching container.
// Every switch of the same task on the page follows (the solution and the figure of a planet together).
// Without this script, and in print, the page shows each picker's initial variant and names it.
"use strict";
(function () {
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
