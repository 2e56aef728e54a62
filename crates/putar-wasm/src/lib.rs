//! WebAssembly face of putar for the third-person camera demo in `web/`.
//!
//! The page does no rotation math: it forwards input to the exports in [`exports`] (plain
//! `extern "C"` functions over one [`demo::Demo`], no bindings generator needed) and reads back
//! matrices, the camera quaternion, swing paths and panel text from the module's memory. The
//! same [`demo::Demo`] runs natively in the `replay` example, which the browser test uses to
//! check that the page's camera is putar's.
//!
//! ```
//! use putar_wasm::demo::Demo;
//! let mut demo = Demo::new();
//! demo.look_at_marker();
//! demo.step(1.0 / 60.0);
//! assert!(demo.swing_angle() > 0.0);
//! ```

pub mod demo;
pub mod engines;
pub mod exports;
pub mod script;
