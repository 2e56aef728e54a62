//! The demo's simulation: a character walking on a plane, followed by putar's
//! [`ThirdPersonCamera`], plus the naive Euler-angle camera it is compared with.
//!
//! Everything the page draws or prints comes out of [`Demo`]: the view-projection and model
//! matrices, the camera quaternion, the swing paths, the panel text. The wasm exports in
//! [`crate::exports`] are a thin wrapper over one `Demo`; the `replay` example drives the same
//! type natively, which is how the browser test checks that the page really runs putar.

use std::fmt::Write as _;

use putar::camera::{quat_to_yaw_pitch_roll, yaw_pitch_roll_to_quat, ThirdPersonCamera};
use putar::motion::damp_factor;
use putar::{Error, Mat4, Quat, Vec3};

/// Radians of camera turn per pixel of mouse drag.
pub const DRAG_SENSITIVITY: f32 = 0.005;
/// Walking speed in metres per second.
pub const WALK_SPEED: f32 = 4.0;
/// Half-life (seconds) of the character turning to face where it walks.
pub const CHARACTER_TURN_HALF_LIFE: f32 = 0.08;
/// Height of the camera's orbit centre above the character's feet.
pub const PIVOT_HEIGHT: f32 = 1.5;
/// Orbit distance at start.
pub const START_DISTANCE: f32 = 7.0;
/// Pitch at start (radians; negative looks down).
pub const START_PITCH: f32 = -0.35;
/// Closest and farthest zoom.
pub const DISTANCE_RANGE: (f32, f32) = (2.5, 25.0);
/// Zoom speed: the distance is multiplied by `exp(ZOOM_RATE · wheel_pixels)`.
pub const ZOOM_RATE: f32 = 0.0015;
/// Where the marked object (the "look at" target) stands; its centre is 1.2 m up.
pub const MARKER_POSITION: Vec3 = Vec3 { x: 8.0, y: 0.0, z: -10.0 };
/// Height of the marker's centre.
pub const MARKER_CENTRE_HEIGHT: f32 = 1.2;
/// Number of points in each drawn swing path.
pub const PATH_POINTS: usize = 48;
/// The drawn swing paths are scaled towards the orbit centre by this factor, so that the part
/// of the path just next to the camera is in front of it and visible.
pub const PATH_SCALE: f32 = 0.5;
/// Below this remaining swing angle (radians) no path is drawn.
pub const SWING_EPSILON: f32 = 1e-3;
/// Vertical field of view of the perspective projection (radians).
pub const FOV_Y: f32 = 0.96;

/// Offsets into [`Demo::frame`] (f32 slots). `web/main.js` mirrors these.
pub mod frame {
    /// View-projection matrix, 16 floats, column-major.
    pub const VIEW_PROJ: usize = 0;
    /// Character model matrix, 16 floats.
    pub const CHARACTER: usize = 16;
    /// Marker model matrix, 16 floats.
    pub const MARKER: usize = 32;
    /// Camera orientation quaternion x, y, z, w.
    pub const CAMERA_QUAT: usize = 48;
    /// Camera position, 3 floats.
    pub const CAMERA_POS: usize = 52;
    /// Character position, 3 floats.
    pub const CHARACTER_POS: usize = 55;
    /// The orientation the camera is swinging to, x y z w.
    pub const TARGET_QUAT: usize = 58;
    /// Angle (radians) left between the current and the desired orientation.
    pub const SWING_ANGLE: usize = 62;
    /// Orbit distance.
    pub const DISTANCE: usize = 63;
    /// 1 in naive Euler mode, 0 in slerp mode.
    pub const EULER_MODE: usize = 64;
    /// Simulated time in seconds.
    pub const TIME: usize = 65;
    /// Desired yaw (radians).
    pub const YAW: usize = 66;
    /// Desired pitch (radians).
    pub const PITCH: usize = 67;
    /// Number of slots.
    pub const LEN: usize = 68;
}

/// Which interpolation turns the camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Swing {
    /// putar's camera: damped slerp along the shortest arc (the paper's figure 3.1).
    Slerp,
    /// Yaw, pitch and roll damped independently as plain numbers, the naive way.
    NaiveEuler,
}

/// The whole simulation state of the demo page.
///
/// ```
/// use putar_wasm::demo::Demo;
/// let mut demo = Demo::new();
/// demo.drag(100.0, 0.0); // drag the mouse 100 px to the right
/// demo.step(0.5);
/// assert!(demo.camera_orientation().angle_between(putar::Quat::IDENTITY) > 0.1);
/// ```
#[derive(Clone, Debug)]
pub struct Demo {
    camera: ThirdPersonCamera<f32>,
    character: Vec3,
    heading: Quat,
    move_input: (f32, f32),
    swing: Swing,
    /// Yaw, pitch and roll of the displayed orientation in naive Euler mode.
    euler_angles: (f32, f32, f32),
    /// Where the current naive Euler swing started, and the desired (yaw, pitch) it aims at.
    euler_start: Quat,
    euler_aim: (f32, f32),
    viewport: (f32, f32),
    time: f64,
    frame: [f32; frame::LEN],
    paths: [Vec<f32>; 2],
    text: String,
}

impl Default for Demo {
    fn default() -> Self {
        Self::new()
    }
}

impl Demo {
    /// The starting scene: character at the origin facing −Z, camera behind it looking slightly
    /// down, at rest, slerp mode, a 16:9 viewport.
    ///
    /// ```
    /// let demo = putar_wasm::demo::Demo::new();
    /// assert_eq!(demo.character_position(), putar::Vec3::ZERO);
    /// assert!(demo.swing_angle() < 1e-6);
    /// ```
    pub fn new() -> Self {
        let pivot = Vec3::new(0.0, PIVOT_HEIGHT, 0.0);
        let mut camera = ThirdPersonCamera::new(pivot, START_DISTANCE);
        camera.set_yaw_pitch(0.0, START_PITCH);
        camera.snap();
        let mut demo = Self {
            camera,
            character: Vec3::ZERO,
            // The character's model faces its local +Z; turn it to face −Z, away from the camera.
            heading: Quat::look_rotation(-Vec3::Z, Vec3::Y),
            move_input: (0.0, 0.0),
            swing: Swing::Slerp,
            euler_angles: (0.0, START_PITCH, 0.0),
            euler_start: camera.orientation(),
            euler_aim: (0.0, START_PITCH),
            viewport: (1280.0, 720.0),
            time: 0.0,
            frame: [0.0; frame::LEN],
            paths: [Vec::new(), Vec::new()],
            text: String::new(),
        };
        demo.refresh();
        demo
    }

    /// Mouse drag by (dx, dy) pixels: dragging right turns the view right, dragging down tilts
    /// it down. Non-finite input is ignored.
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// demo.drag(-40.0, 0.0);
    /// assert!((demo.desired_yaw() - 0.2).abs() < 1e-6);
    /// ```
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.camera.rotate(-dx * DRAG_SENSITIVITY, -dy * DRAG_SENSITIVITY);
        self.refresh();
    }

    /// Mouse wheel by `pixels` (positive zooms out), clamped to [`DISTANCE_RANGE`].
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// demo.zoom(1e6);
    /// assert_eq!(demo.distance(), putar_wasm::demo::DISTANCE_RANGE.1);
    /// ```
    pub fn zoom(&mut self, pixels: f32) {
        if !pixels.is_finite() {
            return;
        }
        let d =
            (self.camera.distance() * (ZOOM_RATE * pixels).exp()).clamp(DISTANCE_RANGE.0, DISTANCE_RANGE.1);
        // Clamped to a positive finite range, so this cannot fail.
        let _ = self.camera.set_distance(d);
        self.refresh();
    }

    /// Walking input: `forward` and `right` in [−1, 1] (W/S and D/A), relative to where the
    /// camera is aimed. Values are clamped; non-finite ones count as 0.
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// demo.set_move(1.0, 0.0);
    /// demo.step(1.0);
    /// // Walked 4 m away from the camera, along −Z.
    /// assert!(demo.character_position().abs_diff_eq(putar::Vec3::new(0.0, 0.0, -4.0), 1e-5));
    /// ```
    pub fn set_move(&mut self, forward: f32, right: f32) {
        let clean = |v: f32| if v.is_finite() { v.clamp(-1.0, 1.0) } else { 0.0 };
        self.move_input = (clean(forward), clean(right));
    }

    /// Switches between putar's slerp swing and the naive Euler-angle swing. The camera keeps
    /// its aim and its current orientation, only the way it turns changes; the one exception is
    /// leaving a naive swing caught mid-way with some roll left: putar's camera has no roll, so
    /// that roll is dropped.
    ///
    /// ```
    /// use putar_wasm::demo::{Demo, Swing};
    /// let mut demo = Demo::new();
    /// demo.set_swing(Swing::NaiveEuler);
    /// assert_eq!(demo.swing(), Swing::NaiveEuler);
    /// ```
    pub fn set_swing(&mut self, swing: Swing) {
        if swing == self.swing {
            return;
        }
        let shown = self.camera_orientation();
        match swing {
            Swing::NaiveEuler => {
                self.euler_angles = quat_to_yaw_pitch_roll(shown);
                self.euler_start = shown;
                self.euler_aim = (self.camera.yaw(), self.camera.pitch());
            }
            Swing::Slerp => {
                // Restart putar's camera at the orientation shown, still aiming where it aimed.
                let (yaw, pitch) = (self.camera.yaw(), self.camera.pitch());
                // (The camera has no roll: a naive swing caught mid-way with roll left loses it.)
                let (shown_yaw, shown_pitch, _roll) = quat_to_yaw_pitch_roll(shown);
                self.camera.set_yaw_pitch(shown_yaw, shown_pitch);
                self.camera.snap();
                self.camera.set_yaw_pitch(yaw, pitch);
            }
        }
        self.swing = swing;
        self.refresh();
    }

    /// Swings the camera (keeping it on its orbit around the character) so that it looks at
    /// the marked object.
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// demo.look_at_marker();
    /// demo.step(3.0);
    /// let to_marker = (demo.marker_centre() - demo.camera_position()).normalize();
    /// assert!(demo.camera_forward().abs_diff_eq(to_marker, 1e-3));
    /// ```
    pub fn look_at_marker(&mut self) {
        self.camera.look_at(self.marker_centre());
        self.refresh();
    }

    /// Sets the drawing surface size in pixels (for the projection's aspect ratio). Sizes that
    /// are not positive and finite are rejected with an error naming the value.
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// assert!(demo.set_viewport(800.0, 600.0).is_ok());
    /// assert!(demo.set_viewport(0.0, 600.0).is_err());
    /// ```
    pub fn set_viewport(&mut self, width: f32, height: f32) -> Result<(), Error> {
        for (what, v) in [("viewport width", width), ("viewport height", height)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(Error::OutOfRange {
                    what,
                    value: v as f64,
                    expected: "a positive finite number of pixels",
                });
            }
        }
        self.viewport = (width, height);
        self.refresh();
        Ok(())
    }

    /// The drawing surface size in pixels.
    ///
    /// ```
    /// assert_eq!(putar_wasm::demo::Demo::new().viewport(), (1280.0, 720.0));
    /// ```
    pub fn viewport(&self) -> (f32, f32) {
        self.viewport
    }

    /// Advances the simulation by `dt` seconds: the character walks, then the camera follows
    /// it and turns. Frame-rate independent: the camera's orientation after the same inputs is
    /// the same whether the time is covered in big or small steps. `dt` that is not positive
    /// and finite does nothing.
    ///
    /// ```
    /// let mut a = putar_wasm::demo::Demo::new();
    /// let mut b = a.clone();
    /// a.drag(200.0, 50.0);
    /// b.drag(200.0, 50.0);
    /// a.step(0.4);
    /// for _ in 0..24 { b.step(0.4 / 24.0); }
    /// assert!(a.camera_orientation().angle_between(b.camera_orientation()) < 1e-4);
    /// ```
    pub fn step(&mut self, dt: f32) {
        if !(dt > 0.0 && dt.is_finite()) {
            return;
        }
        self.walk(dt);
        self.camera.set_target(self.pivot());
        match self.swing {
            Swing::Slerp => self.camera.update(dt),
            Swing::NaiveEuler => {
                self.sync_euler_aim();
                let aim = self.euler_aim;
                let f = damp_factor(self.camera.half_life(), dt);
                // Each angle on its own, towards the aim (roll towards 0), the naive way.
                let (y, p, r) = self.euler_angles;
                self.euler_angles = (y + (aim.0 - y) * f, p + (aim.1 - p) * f, r - r * f);
                // Keep putar's camera in step too, so switching back is seamless.
                self.camera.update(dt);
            }
        }
        self.time += dt as f64;
        self.refresh();
    }

    fn walk(&mut self, dt: f32) {
        let (f, r) = self.move_input;
        if f == 0.0 && r == 0.0 {
            return;
        }
        // Walk relative to where the player aims the camera (its desired yaw), on the ground.
        let aim = Quat::from_rotation_y(self.camera.yaw());
        let forward = aim * -Vec3::Z;
        let right = aim * Vec3::X;
        let mut dir = forward * f + right * r;
        let len = dir.length();
        if len > 1.0 {
            dir /= len;
        }
        self.character += dir * (WALK_SPEED * dt);
        if let Ok(facing) = Quat::try_look_rotation(dir, Vec3::Y) {
            self.heading = self.heading.damp(facing, CHARACTER_TURN_HALF_LIFE, dt);
        }
    }

    /// In Euler mode, a new aim starts a new naive swing from the orientation shown.
    fn sync_euler_aim(&mut self) {
        let aim = (self.camera.yaw(), self.camera.pitch());
        if self.swing == Swing::NaiveEuler && aim != self.euler_aim {
            self.euler_aim = aim;
            self.euler_start = self.euler_orientation();
        }
    }

    fn pivot(&self) -> Vec3 {
        self.character + Vec3::new(0.0, PIVOT_HEIGHT, 0.0)
    }

    fn euler_orientation(&self) -> Quat {
        yaw_pitch_roll_to_quat(self.euler_angles.0, self.euler_angles.1, self.euler_angles.2)
    }

    /// The orientation shown (camera-local → world; the camera looks down its local −Z).
    ///
    /// ```
    /// let demo = putar_wasm::demo::Demo::new();
    /// assert!(demo.camera_orientation().is_normalized());
    /// ```
    pub fn camera_orientation(&self) -> Quat {
        match self.swing {
            Swing::Slerp => self.camera.orientation(),
            Swing::NaiveEuler => self.euler_orientation(),
        }
    }

    /// The orientation the camera is swinging to.
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// demo.drag(50.0, 0.0);
    /// assert!(demo.target_orientation().angle_between(demo.camera_orientation()) > 0.2);
    /// ```
    pub fn target_orientation(&self) -> Quat {
        self.camera.desired_orientation()
    }

    /// Angle (radians) left to swing.
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// demo.drag(0.0, 20.0);
    /// assert!((demo.swing_angle() - 0.1).abs() < 1e-5);
    /// ```
    pub fn swing_angle(&self) -> f32 {
        self.camera_orientation().angle_between(self.target_orientation())
    }

    /// Camera position in the world.
    ///
    /// ```
    /// let demo = putar_wasm::demo::Demo::new();
    /// assert!(demo.camera_position().z > 0.0); // behind the character, which faces −Z
    /// ```
    pub fn camera_position(&self) -> Vec3 {
        match self.swing {
            Swing::Slerp => self.camera.position(),
            Swing::NaiveEuler => self.pivot() + self.euler_orientation() * Vec3::Z * self.camera.distance(),
        }
    }

    /// Unit view direction of the camera.
    ///
    /// ```
    /// let demo = putar_wasm::demo::Demo::new();
    /// assert!(demo.camera_forward().y < 0.0); // it starts looking slightly down
    /// ```
    pub fn camera_forward(&self) -> Vec3 {
        self.camera_orientation() * -Vec3::Z
    }

    /// Character position (its feet).
    ///
    /// ```
    /// assert_eq!(putar_wasm::demo::Demo::new().character_position().y, 0.0);
    /// ```
    pub fn character_position(&self) -> Vec3 {
        self.character
    }

    /// Centre of the marked object.
    ///
    /// ```
    /// assert!(putar_wasm::demo::Demo::new().marker_centre().y > 1.0);
    /// ```
    pub fn marker_centre(&self) -> Vec3 {
        MARKER_POSITION + Vec3::new(0.0, MARKER_CENTRE_HEIGHT, 0.0)
    }

    /// Orbit distance.
    ///
    /// ```
    /// assert_eq!(putar_wasm::demo::Demo::new().distance(), putar_wasm::demo::START_DISTANCE);
    /// ```
    pub fn distance(&self) -> f32 {
        self.camera.distance()
    }

    /// Desired yaw (radians, in (−π, π]).
    ///
    /// ```
    /// assert_eq!(putar_wasm::demo::Demo::new().desired_yaw(), 0.0);
    /// ```
    pub fn desired_yaw(&self) -> f32 {
        self.camera.yaw()
    }

    /// Desired pitch (radians).
    ///
    /// ```
    /// assert_eq!(putar_wasm::demo::Demo::new().desired_pitch(), putar_wasm::demo::START_PITCH);
    /// ```
    pub fn desired_pitch(&self) -> f32 {
        self.camera.pitch()
    }

    /// The current swing mode.
    ///
    /// ```
    /// assert_eq!(putar_wasm::demo::Demo::new().swing(), putar_wasm::demo::Swing::Slerp);
    /// ```
    pub fn swing(&self) -> Swing {
        self.swing
    }

    /// Simulated time in seconds.
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// demo.step(0.25);
    /// assert_eq!(demo.time(), 0.25);
    /// ```
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The frame record (see [`frame`] for the layout).
    ///
    /// ```
    /// use putar_wasm::demo::{frame, Demo};
    /// let demo = Demo::new();
    /// assert_eq!(demo.frame()[frame::CAMERA_QUAT + 3], demo.camera_orientation().w);
    /// ```
    pub fn frame(&self) -> &[f32; frame::LEN] {
        &self.frame
    }

    /// A drawn swing path as flat x, y, z triples: `0` the slerp arc (red), `1` the naive Euler
    /// path (drawn only in Euler mode). Empty while the camera is at rest or for other kinds.
    ///
    /// ```
    /// let mut demo = putar_wasm::demo::Demo::new();
    /// assert!(demo.path(0).is_empty());
    /// demo.drag(80.0, 0.0);
    /// assert_eq!(demo.path(0).len(), 3 * putar_wasm::demo::PATH_POINTS);
    /// assert!(demo.path(1).is_empty());
    /// ```
    pub fn path(&self, kind: usize) -> &[f32] {
        self.paths.get(kind).map_or(&[], |p| p.as_slice())
    }

    /// The panel text: quaternion, rotation matrix, Euler angles, mode.
    ///
    /// ```
    /// let demo = putar_wasm::demo::Demo::new();
    /// assert!(demo.text().contains("i + ") || demo.text().contains("i - "));
    /// ```
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Recomputes the frame record, the paths and the panel text from the state.
    fn refresh(&mut self) {
        self.sync_euler_aim();
        let q = self.camera_orientation();
        let target = self.target_orientation();
        let pos = self.camera_position();
        let view = match self.swing {
            Swing::Slerp => self.camera.view_matrix(),
            Swing::NaiveEuler => {
                // The same world → camera matrix for the naive camera: [Rᵀ | −Rᵀ p].
                let inv = q.conjugate();
                Mat4::from_mat3_translation(inv.to_mat3(), -(inv * pos))
            }
        };
        let proj = perspective(FOV_Y, self.viewport.0 / self.viewport.1, 0.1, 300.0);
        let view_proj = proj * view;
        let character = Mat4::from_rotation_translation(self.heading, self.character);
        let marker = Mat4::from_rotation_translation(Quat::IDENTITY, MARKER_POSITION);
        let f = &mut self.frame;
        f[frame::VIEW_PROJ..frame::VIEW_PROJ + 16].copy_from_slice(&view_proj.to_cols_array());
        f[frame::CHARACTER..frame::CHARACTER + 16].copy_from_slice(&character.to_cols_array());
        f[frame::MARKER..frame::MARKER + 16].copy_from_slice(&marker.to_cols_array());
        f[frame::CAMERA_QUAT..frame::CAMERA_QUAT + 4].copy_from_slice(&q.to_array());
        f[frame::CAMERA_POS..frame::CAMERA_POS + 3].copy_from_slice(&<[f32; 3]>::from(pos));
        f[frame::CHARACTER_POS..frame::CHARACTER_POS + 3].copy_from_slice(&<[f32; 3]>::from(self.character));
        f[frame::TARGET_QUAT..frame::TARGET_QUAT + 4].copy_from_slice(&target.to_array());
        let swing = q.angle_between(target);
        f[frame::SWING_ANGLE] = swing;
        f[frame::DISTANCE] = self.camera.distance();
        f[frame::EULER_MODE] = if self.swing == Swing::NaiveEuler { 1.0 } else { 0.0 };
        f[frame::TIME] = self.time as f32;
        f[frame::YAW] = self.camera.yaw();
        f[frame::PITCH] = self.camera.pitch();

        for p in self.paths.iter_mut() {
            p.clear();
        }
        if swing > SWING_EPSILON {
            let pivot = self.pivot();
            let scale = self.camera.distance() * PATH_SCALE;
            let start = match self.swing {
                Swing::Slerp => self.camera.arc_start(),
                Swing::NaiveEuler => self.euler_start,
            };
            let mut push = |kind: usize, points: Vec<Vec3>| {
                for p in points {
                    self.paths[kind].extend_from_slice(&<[f32; 3]>::from(pivot + p * scale));
                }
            };
            push(0, putar::camera::slerp_path(start, target, PATH_POINTS));
            if self.swing == Swing::NaiveEuler {
                push(1, putar::camera::euler_path(start, target, PATH_POINTS));
            }
        }
        self.text = panel_text(self, q, swing);
    }
}

/// Right-handed perspective projection onto WebGL clip space (−Z forward, depth in [−1, 1]).
/// A projection, not a rotation: it lives here because only the page needs it.
fn perspective(fov_y: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let f = 1.0 / (fov_y * 0.5).tan();
    let nf = 1.0 / (near - far);
    Mat4::from_cols(
        [f / aspect, 0.0, 0.0, 0.0],
        [0.0, f, 0.0, 0.0],
        [0.0, 0.0, (far + near) * nf, -1.0],
        [0.0, 0.0, 2.0 * far * near * nf, 0.0],
    )
}

fn panel_text(demo: &Demo, q: Quat, swing: f32) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "camera quaternion (w + xi + yj + zk)\n  {q:.4}");
    let m = q.to_mat3();
    let _ = writeln!(s, "rotation matrix (acts on column vectors)");
    for r in 0..3 {
        let _ = writeln!(s, "  [{:8.4} {:8.4} {:8.4} ]", m.get(r, 0), m.get(r, 1), m.get(r, 2));
    }
    s.push_str(&crate::engines::euler_lines(q));
    let mode = match demo.swing {
        Swing::Slerp => "slerp (putar ThirdPersonCamera, damped)",
        Swing::NaiveEuler => "naive Euler (yaw, pitch lerped)",
    };
    let _ =
        writeln!(s, "swing: {mode}\n  {:.1}° to go, distance {:.2} m", swing.to_degrees(), demo.distance());
    let c = demo.character;
    let _ = write!(s, "character at ({:.2}, {:.2}, {:.2})", c.x, c.y, c.z);
    s
}
