// annotator: keyboard and pointer rules that viser's page lacks (loaded by annotator/app/shell.py).
// - Escape in a text box leaves it and gives the keyboard back to the 3D view (the hotkeys);
//   Enter in a one-line text box does the same, after viser has its value.
// - The click that leaves a text box only leaves it: it never reaches the scene, so it cannot
//   move the tool.
(() => {
  "use strict";
  const isText = (el) =>
    !!el && (el.tagName === "TEXTAREA" || el.isContentEditable ||
      (el.tagName === "INPUT" && !["button", "checkbox", "radio", "range", "submit"].includes(el.type)));
  const leave = () => {
    const el = document.activeElement;
    if (isText(el)) el.blur();
    const canvas = document.querySelector("canvas");
    if (canvas) {
      if (!canvas.hasAttribute("tabindex")) canvas.setAttribute("tabindex", "-1");
      canvas.focus({ preventScroll: true });
    }
  };
  window.addEventListener("keydown", (e) => {
    if (!isText(e.target)) return;
    const oneLine = e.target.tagName === "INPUT";
    if (e.key === "Escape" || (e.key === "Enter" && oneLine && !e.isComposing)) {
      e.preventDefault();
      e.stopPropagation();
      leave();
    }
  }, true);
  let swallowing = false;
  const swallow = (e) => {
    if (!swallowing) return;
    e.stopPropagation();
    e.preventDefault();
    if (e.type === "click") swallowing = false;
  };
  window.addEventListener("pointerdown", (e) => {
    if (e.target && e.target.tagName === "CANVAS" && isText(document.activeElement)) {
      swallowing = true;
      leave();
      e.stopPropagation();
      e.preventDefault();
      setTimeout(() => { swallowing = false; }, 1000);
    }
  }, true);
  for (const type of ["pointerup", "pointermove", "mousedown", "mouseup", "click"]) {
    window.addEventListener(type, swallow, true);
  }
})();
