// touch.js — fingers on the explorer's canvas, handed to the explorer as the mouse input it already
// reads (docs/web.md, "Touch"). Emscripten's GLFW would take a touch as a mouse button without a
// position, so the page takes touch events on the canvas first and dispatches mouse events instead:
//   one finger moved        a left drag where it started: orbits on the viewport, drags a slider
//   one finger tapped       a left click: selects the object under it, presses a button
//   one finger held still   a right click where it rests, after kLongPressMs: the context menu
//                           (the viewport's, or a slider's "Animate this field...")
//   two fingers             a pinch: wheel steps at their centre, so the camera's distance follows
//                           the fingers' distance
// Touches that start elsewhere (the page's own controls) and the mouse are left alone.
'use strict';
(() => {
  const kTapSlop = 10;          // CSS pixels a finger may wander and still tap or hold
  const kLongPressMs = 500;
  // One wheel step scales the camera's distance by 0.9 (camera_control.h, CameraControl::zoom), so a
  // pinch that changes the fingers' distance by the factor s takes ln(s) / ln(1 / 0.9) steps.
  const kStepLog = Math.log(1 / 0.9);
  // A wheel step as the browser reports a mouse's notch: 100 CSS pixels (glfw_compat.h: wheelSteps).
  const kPixelsPerStep = 100;
  const canvas = document.getElementById('canvas');
  let gesture = null;  // { kind: 'pending' | 'drag' | 'pinch' | 'held', ... }

  function mouse(type, x, y, button) {
    const buttons = type === 'mouseup' ? 0 : button === 2 ? 2 : type === 'mousedown' ? 1 : 0;
    canvas.dispatchEvent(new MouseEvent(type, { clientX: x, clientY: y, screenX: x, screenY: y, button, buttons,
                                                bubbles: true, cancelable: true, view: window }));
  }
  function wheel(x, y, steps) {
    canvas.dispatchEvent(new WheelEvent('wheel', { clientX: x, clientY: y, deltaY: -steps * kPixelsPerStep,
                                                   deltaMode: 0, bubbles: true, cancelable: true, view: window }));
  }
  const find = (list, id) => Array.prototype.find.call(list, (t) => t.identifier === id);
  const centre = (a, b) => [(a.clientX + b.clientX) / 2, (a.clientY + b.clientY) / 2];
  const distance = (a, b) => Math.max(1, Math.hypot(a.clientX - b.clientX, a.clientY - b.clientY));

  function cancelHold() {
    if (gesture && gesture.timer) clearTimeout(gesture.timer);
  }
  // Ends a drag in progress with the button's release, so the explorer ends its orbit or slider drag.
  function endDrag() {
    if (gesture && gesture.kind === 'drag') mouse('mouseup', gesture.x, gesture.y, 0);
  }
  function longPress() {
    if (!gesture || gesture.kind !== 'pending') return;
    mouse('mousedown', gesture.x0, gesture.y0, 2);
    mouse('mouseup', gesture.x0, gesture.y0, 2);
    gesture = { kind: 'held' };  // the rest of this touch is ignored: the menu is open under it
  }

  function onStart(event) {
    if (event.target !== canvas) return;
    event.preventDefault();
    event.stopPropagation();
    const touches = event.touches;
    if (touches.length === 1) {
      const t = touches[0];
      gesture = { kind: 'pending', id: t.identifier, x0: t.clientX, y0: t.clientY, x: t.clientX, y: t.clientY,
                  since: event.timeStamp, timer: setTimeout(longPress, kLongPressMs) };
      mouse('mousemove', t.clientX, t.clientY, 0);  // the explorer and ImGui learn where the finger is
    } else if (touches.length === 2) {
      cancelHold();
      endDrag();
      const [x, y] = centre(touches[0], touches[1]);
      gesture = { kind: 'pinch', ids: [touches[0].identifier, touches[1].identifier], distance: distance(touches[0], touches[1]),
                  steps: 0 };
      mouse('mousemove', x, y, 0);
    } else {
      cancelHold();
      endDrag();
      gesture = { kind: 'held' };  // three fingers or more: nothing, until every finger is lifted
    }
  }

  function onMove(event) {
    if (event.target !== canvas) return;
    event.preventDefault();
    event.stopPropagation();
    if (!gesture) return;
    if (gesture.kind === 'pending' || gesture.kind === 'drag') {
      const t = find(event.touches, gesture.id);
      if (!t) return;
      if (gesture.kind === 'pending') {
        if (Math.hypot(t.clientX - gesture.x0, t.clientY - gesture.y0) <= kTapSlop) return;
        cancelHold();
        gesture.kind = 'drag';
        mouse('mousedown', gesture.x0, gesture.y0, 0);  // pressed where the finger landed, as a mouse would be
      }
      gesture.x = t.clientX;
      gesture.y = t.clientY;
      mouse('mousemove', t.clientX, t.clientY, 0);
    } else if (gesture.kind === 'pinch') {
      const a = find(event.touches, gesture.ids[0]), b = find(event.touches, gesture.ids[1]);
      if (!a || !b) return;
      const d = distance(a, b);
      gesture.steps += Math.log(d / gesture.distance) / kStepLog;
      gesture.distance = d;
      const [x, y] = centre(a, b);
      mouse('mousemove', x, y, 0);
      // Whole steps only: Emscripten's GLFW rounds a smaller wheel delta up to one step.
      while (gesture.steps >= 1) { wheel(x, y, 1); gesture.steps -= 1; }
      while (gesture.steps <= -1) { wheel(x, y, -1); gesture.steps += 1; }
    }
  }

  function onEnd(event) {
    if (event.target !== canvas) return;
    event.preventDefault();
    event.stopPropagation();
    if (!gesture) return;
    if (event.touches.length > 0) {
      // A finger of a pinch lifted: the other one must not start an orbit where it rests.
      if (gesture.kind === 'pinch') gesture = { kind: 'held' };
      return;
    }
    cancelHold();
    if (gesture.kind === 'pending' && event.type === 'touchend') {
      // Held long enough, but the timer has not run yet (a browser runs input before late timers
      // while a frame keeps it busy): still a long press.
      if (event.timeStamp - gesture.since >= kLongPressMs) {
        longPress();
      } else {
        mouse('mousedown', gesture.x0, gesture.y0, 0);
        mouse('mouseup', gesture.x0, gesture.y0, 0);
      }
    }
    endDrag();
    gesture = null;
  }

  const options = { capture: true, passive: false };
  window.addEventListener('touchstart', onStart, options);
  window.addEventListener('touchmove', onMove, options);
  window.addEventListener('touchend', onEnd, options);
  window.addEventListener('touchcancel', onEnd, options);
})();
