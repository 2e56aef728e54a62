//! Input scripts: a plain-text list of the inputs a person gives the page, replayed on a
//! [`Demo`]. The browser test performs a script with real mouse and keyboard events and
//! `__putarTest.step`, and the `replay` example runs the same script natively; the two camera
//! quaternions must agree.
//!
//! One command per line, `#` starts a comment:
//!
//! | command | meaning |
//! |---|---|
//! | `viewport W H` | canvas size in pixels |
//! | `drag DX DY` | mouse drag by DX, DY pixels |
//! | `zoom D` | mouse wheel by D pixels |
//! | `move F R` | walking input (W/S = F ±1, D/A = R ±1) until changed |
//! | `euler 0\|1` | slerp or naive Euler swing |
//! | `lookat` | the "look at" button |
//! | `step DT N` | N frames of DT seconds |
//!
//! ```
//! use putar_wasm::script::{parse, run};
//! let cmds = parse("drag 100 0\nstep 0.016 10\n").unwrap();
//! let demo = run(&cmds);
//! assert!(demo.time() > 0.15);
//! ```

use putar::Error;

use crate::demo::{Demo, Swing};

/// One input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// Canvas size in pixels.
    Viewport(f32, f32),
    /// Mouse drag by (dx, dy) pixels.
    Drag(f32, f32),
    /// Mouse wheel by pixels.
    Zoom(f32),
    /// Walking input (forward, right).
    Move(f32, f32),
    /// Swing mode: true for naive Euler.
    Euler(bool),
    /// The "look at" button.
    LookAt,
    /// `n` frames of `dt` seconds.
    Step(f32, u32),
}

fn number(what: &'static str, line: usize, tok: Option<&str>) -> Result<f32, Error> {
    let tok = tok.ok_or_else(|| Error::Parse { what, reason: format!("line {line}: missing number") })?;
    let v: f32 = tok
        .parse()
        .map_err(|_| Error::Parse { what, reason: format!("line {line}: {tok:?} is not a number") })?;
    if !v.is_finite() {
        return Err(Error::Parse { what, reason: format!("line {line}: {tok:?} is not finite") });
    }
    Ok(v)
}

/// Parses a script; errors name the line and what was wrong.
///
/// ```
/// use putar_wasm::script::{parse, Command};
/// assert_eq!(parse("lookat # the button").unwrap(), vec![Command::LookAt]);
/// assert!(parse("step 0.1").unwrap_err().to_string().contains("line 1"));
/// assert!(parse("jump 3").is_err());
/// ```
pub fn parse(text: &str) -> Result<Vec<Command>, Error> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let body = raw.split('#').next().unwrap_or("");
        let mut tok = body.split_whitespace();
        let Some(cmd) = tok.next() else { continue };
        let what = "input script";
        let c = match cmd {
            "viewport" => Command::Viewport(number(what, line, tok.next())?, number(what, line, tok.next())?),
            "drag" => Command::Drag(number(what, line, tok.next())?, number(what, line, tok.next())?),
            "zoom" => Command::Zoom(number(what, line, tok.next())?),
            "move" => Command::Move(number(what, line, tok.next())?, number(what, line, tok.next())?),
            "euler" => match tok.next() {
                Some("0") => Command::Euler(false),
                Some("1") => Command::Euler(true),
                other => {
                    return Err(Error::Parse { what, reason: format!("line {line}: euler takes 0 or 1, got {other:?}") })
                }
            },
            "lookat" => Command::LookAt,
            "step" => {
                let dt = number(what, line, tok.next())?;
                let n = number(what, line, tok.next())?;
                if dt <= 0.0 || n < 1.0 || n.fract() != 0.0 {
                    return Err(Error::Parse {
                        what,
                        reason: format!("line {line}: step needs dt > 0 and a whole count ≥ 1, got {dt} {n}"),
                    });
                }
                Command::Step(dt, n as u32)
            }
            other => {
                return Err(Error::Parse {
                    what,
                    reason: format!(
                        "line {line}: unknown command {other:?} (expected viewport, drag, zoom, move, euler, lookat, step)"
                    ),
                })
            }
        };
        if tok.next().is_some() {
            return Err(Error::Parse { what, reason: format!("line {line}: too many arguments for {cmd}") });
        }
        out.push(c);
    }
    Ok(out)
}

/// Applies one command to a demo.
///
/// ```
/// use putar_wasm::{demo::Demo, script::{apply, Command}};
/// let mut demo = Demo::new();
/// apply(&mut demo, Command::Step(0.5, 2));
/// assert_eq!(demo.time(), 1.0);
/// ```
pub fn apply(demo: &mut Demo, c: Command) {
    match c {
        Command::Viewport(w, h) => {
            // The parser only lets finite numbers through; a non-positive size is ignored,
            // exactly as the page ignores it.
            let _ = demo.set_viewport(w, h);
        }
        Command::Drag(dx, dy) => demo.drag(dx, dy),
        Command::Zoom(d) => demo.zoom(d),
        Command::Move(f, r) => demo.set_move(f, r),
        Command::Euler(on) => demo.set_swing(if on { Swing::NaiveEuler } else { Swing::Slerp }),
        Command::LookAt => demo.look_at_marker(),
        Command::Step(dt, n) => {
            for _ in 0..n {
                demo.step(dt);
            }
        }
    }
}

/// Runs a whole script on a fresh [`Demo`].
///
/// ```
/// use putar_wasm::script::{run, Command};
/// let demo = run(&[Command::Move(1.0, 0.0), Command::Step(0.25, 4)]);
/// assert!((demo.character_position().z + 4.0).abs() < 1e-5);
/// ```
pub fn run(commands: &[Command]) -> Demo {
    let mut demo = Demo::new();
    for c in commands {
        apply(&mut demo, *c);
    }
    demo
}
