//! The C-ABI exports the page calls (`putar_demo_*`). One [`Demo`] lives in module-global
//! state; buffers are handed to JavaScript as pointers into the module's linear memory, valid
//! until the next call that changes the demo (the page re-reads them every frame).
//!
//! The functions are ordinary Rust functions too, so they are tested natively:
//!
//! ```
//! use putar_wasm::exports::*;
//! putar_demo_reset();
//! putar_demo_drag(120.0, 0.0);
//! putar_demo_step(0.1);
//! assert!(putar_demo_path_len(0) > 0);
//! ```

use std::cell::RefCell;

use crate::demo::{frame, Demo, Swing};

thread_local! {
    static DEMO: RefCell<Demo> = RefCell::new(Demo::new());
}

fn with<R>(f: impl FnOnce(&mut Demo) -> R) -> R {
    DEMO.with(|d| f(&mut d.borrow_mut()))
}

/// Puts the demo back in its starting state (keeping the viewport size).
///
/// ```
/// putar_wasm::exports::putar_demo_reset();
/// assert_eq!(putar_wasm::exports::putar_demo_euler_mode(), 0);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_reset() {
    with(|d| {
        let viewport = d.viewport();
        *d = Demo::new();
        let _ = d.set_viewport(viewport.0, viewport.1);
    });
}

/// Sets the canvas size in pixels; returns 1 if accepted, 0 if rejected (not positive/finite).
///
/// ```
/// assert_eq!(putar_wasm::exports::putar_demo_set_viewport(640.0, 480.0), 1);
/// assert_eq!(putar_wasm::exports::putar_demo_set_viewport(-1.0, 480.0), 0);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_set_viewport(width: f32, height: f32) -> u32 {
    with(|d| d.set_viewport(width, height).is_ok() as u32)
}

/// Mouse drag by (dx, dy) pixels; see [`Demo::drag`].
///
/// ```
/// putar_wasm::exports::putar_demo_reset();
/// putar_wasm::exports::putar_demo_drag(10.0, 0.0);
/// assert!(putar_wasm::exports::putar_demo_swing_angle() > 0.0);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_drag(dx: f32, dy: f32) {
    with(|d| d.drag(dx, dy));
}

/// Mouse wheel by `pixels` (positive zooms out); see [`Demo::zoom`].
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// let before = putar_demo_distance();
/// putar_demo_zoom(100.0);
/// assert!(putar_demo_distance() > before);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_zoom(pixels: f32) {
    with(|d| d.zoom(pixels));
}

/// Walking input in [−1, 1]; see [`Demo::set_move`].
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// putar_demo_set_move(0.0, 1.0);
/// putar_demo_step(0.5);
/// putar_demo_set_move(0.0, 0.0);
/// let f = unsafe { std::slice::from_raw_parts(putar_demo_frame(), putar_demo_frame_len() as usize) };
/// assert!((f[putar_wasm::demo::frame::CHARACTER_POS] - 2.0).abs() < 1e-5); // walked 2 m right
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_set_move(forward: f32, right: f32) {
    with(|d| d.set_move(forward, right));
}

/// 1 switches to the naive Euler swing, 0 back to putar's slerp; see [`Demo::set_swing`].
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// putar_demo_set_euler_mode(1);
/// assert_eq!(putar_demo_euler_mode(), 1);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_set_euler_mode(on: u32) {
    with(|d| d.set_swing(if on != 0 { Swing::NaiveEuler } else { Swing::Slerp }));
}

/// 1 in naive Euler mode, 0 in slerp mode.
///
/// ```
/// putar_wasm::exports::putar_demo_reset();
/// assert_eq!(putar_wasm::exports::putar_demo_euler_mode(), 0);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_euler_mode() -> u32 {
    with(|d| (d.swing() == Swing::NaiveEuler) as u32)
}

/// Swing the camera to look at the marked object; see [`Demo::look_at_marker`].
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// putar_demo_look_at_marker();
/// assert!(putar_demo_swing_angle() > 0.1);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_look_at_marker() {
    with(|d| d.look_at_marker());
}

/// Advances the simulation by `dt` seconds; see [`Demo::step`].
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// putar_demo_drag(0.0, 30.0);
/// let before = putar_demo_swing_angle();
/// putar_demo_step(0.15); // one half-life
/// assert!((putar_demo_swing_angle() - before / 2.0).abs() < 1e-4);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_step(dt: f32) {
    with(|d| d.step(dt));
}

/// Angle (radians) left to swing.
///
/// ```
/// putar_wasm::exports::putar_demo_reset();
/// assert!(putar_wasm::exports::putar_demo_swing_angle() < 1e-6);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_swing_angle() -> f32 {
    with(|d| d.swing_angle())
}

/// Orbit distance.
///
/// ```
/// putar_wasm::exports::putar_demo_reset();
/// assert_eq!(putar_wasm::exports::putar_demo_distance(), putar_wasm::demo::START_DISTANCE);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_distance() -> f32 {
    with(|d| d.distance())
}

/// Pointer to the frame record ([`frame::LEN`] floats; layout in [`frame`]).
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// let f = unsafe { std::slice::from_raw_parts(putar_demo_frame(), putar_demo_frame_len() as usize) };
/// let w = putar_wasm::demo::Demo::new().camera_orientation().w;
/// assert_eq!(f[putar_wasm::demo::frame::CAMERA_QUAT + 3], w);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_frame() -> *const f32 {
    with(|d| d.frame().as_ptr())
}

/// Number of floats in the frame record.
///
/// ```
/// assert_eq!(putar_wasm::exports::putar_demo_frame_len(), 68);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_frame_len() -> u32 {
    frame::LEN as u32
}

/// Pointer to swing path `kind` (0 slerp arc, 1 naive Euler path) as x, y, z triples.
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// assert_eq!(putar_demo_path_len(0), 0);
/// assert!(!putar_demo_path(0).is_null());
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_path(kind: u32) -> *const f32 {
    with(|d| d.path(kind as usize).as_ptr())
}

/// Number of floats (3 per point) in swing path `kind`.
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// putar_demo_drag(50.0, 0.0);
/// assert_eq!(putar_demo_path_len(0), 3 * putar_wasm::demo::PATH_POINTS as u32);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_path_len(kind: u32) -> u32 {
    with(|d| d.path(kind as usize).len() as u32)
}

/// Pointer to the panel text (UTF-8, [`putar_demo_text_len`] bytes).
///
/// ```
/// use putar_wasm::exports::*;
/// putar_demo_reset();
/// let t = unsafe { std::slice::from_raw_parts(putar_demo_text(), putar_demo_text_len() as usize) };
/// assert!(std::str::from_utf8(t).unwrap().starts_with("camera quaternion"));
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_text() -> *const u8 {
    with(|d| d.text().as_ptr())
}

/// Length in bytes of the panel text.
///
/// ```
/// putar_wasm::exports::putar_demo_reset();
/// assert!(putar_wasm::exports::putar_demo_text_len() > 20);
/// ```
#[no_mangle]
pub extern "C" fn putar_demo_text_len() -> u32 {
    with(|d| d.text().len() as u32)
}
