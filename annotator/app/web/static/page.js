// annotator: keyboard and pointer rules that viser's page lacks (loaded by annotator/app/web/shell.py).
// - Escape in a text box leaves it and gives the keyboard back to the 3D view (the hotkeys);
//   Enter in a one-line text box does the same, after viser has its value.
// - The click that leaves a text box only leaves it: it never reaches the scene, so it cannot
//   move the tool.
// - viser sends a text box's value at most every 50 ms: a hotkey pressed right after leaving
//   the box waits HOLD_MS, so the command reaches the server after the box's last value.
// - Choosing a dropdown's option (click or Enter) leaves the dropdown too.
// - The canvas renders at a fixed device pixel ratio the server knows (below).
(() => {
  "use strict";
  // The canvas renders at one fixed device pixel ratio, which the server is told (the
  // annotator_dpr cookie goes with the websocket handshake): viser reports the camera image
  // in device pixels and lowers its resolution when rendering is slow, while the app frames
  // the view in CSS pixels around its 400 px panel (annotator/app/camera.py view_shape).
  // viser reads ?fixedDpr= when its bundle starts, after this classic script has run.
  try {
    const params = new URLSearchParams(location.search);
    let dpr = parseFloat(params.get("fixedDpr"));
    if (!(dpr > 0)) {
      dpr = Math.min(2, Math.max(1, window.devicePixelRatio || 1));
      params.set("fixedDpr", String(dpr));
      history.replaceState(history.state, "", location.pathname + "?" + params.toString() + location.hash);
    }
    document.cookie = "annotator_dpr=" + dpr + "; path=/; SameSite=Strict";
  } catch (err) { /* no history or cookies: the server assumes 1 */ }
  const isText = (el) =>
    !!el && (el.tagName === "TEXTAREA" || el.isContentEditable ||
      (el.tagName === "INPUT" && !["button", "checkbox", "radio", "range", "submit"].includes(el.type)));
  const isCombo = (el) => !!el && el.getAttribute && el.getAttribute("aria-haspopup") === "listbox";
  const HOLD_MS = 120;
  let heldUntil = 0;
  const leave = () => {
    heldUntil = performance.now() + HOLD_MS;
    const el = document.activeElement;
    if (isText(el)) el.blur();
    const canvas = document.querySelector("canvas");
    if (canvas) {
      if (!canvas.hasAttribute("tabindex")) canvas.setAttribute("tabindex", "-1");
      canvas.focus({ preventScroll: true });
    }
  };
  window.addEventListener("keydown", (e) => {
    if (!isText(e.target)) {
      const wait = heldUntil - performance.now();
      if (wait > 0 && !e.annotatorReplay) {
        e.preventDefault();
        e.stopPropagation();
        const init = { key: e.key, code: e.code, ctrlKey: e.ctrlKey, shiftKey: e.shiftKey, altKey: e.altKey,
                       metaKey: e.metaKey, repeat: e.repeat, bubbles: true, cancelable: true };
        setTimeout(() => {
          const again = new KeyboardEvent("keydown", init);
          again.annotatorReplay = true;
          (document.activeElement || document.body).dispatchEvent(again);
        }, wait);
      }
      return;
    }
    const oneLine = e.target.tagName === "INPUT";
    if (e.key === "Enter" && isCombo(e.target)) {  // the dropdown picks with Enter; then leave it
      setTimeout(leave, 30);
      return;
    }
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
  // A dropdown (viser's searchable select) keeps the focus once an option is chosen, so the
  // next key typed into it (U typed "u" into the frame list's filter): choosing an option
  // leaves it, as Escape does, once the select has taken the choice.
  window.addEventListener("click", (e) => {
    if (e.target && e.target.closest && e.target.closest('[role="option"]')) setTimeout(leave, 30);
  }, true);
})();
