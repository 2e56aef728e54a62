//! The `putar` command line: convert one rotation (or a stream of them) between engine frames
//! and representations. All rotation math is in the `putar` crate; this is parsing and printing.

use clap::{Args, Parser, Subcommand, ValueEnum};
use putar::convention::{
    blender, godot, source::QAngle, threejs, unity, unreal::Rotator, EngineEuler, EulerOrder,
};
use putar::{DMat3, DQuat, DVec3, EulerSeq, Frame};
use std::fmt::Write as _;
use std::io::{BufRead, Write};
use std::process::ExitCode;

const ABOUT: &str = "Convert rotations between game engines and representations.";

const AFTER_HELP: &str = "\
Example:
  putar convert --unity-euler 30,45,0 --to unreal
  putar convert --quat 0,0.7071068,0,0.7071068 --from gltf --to blender --as quat --json";

const CONVERT_AFTER_HELP: &str = "\
Examples:
  putar convert --unity-euler 30,45,0 --to unreal --as rotator
  putar convert --euler 30,45,60 --seq ZXY --degrees --from godot --to unity
  putar convert --matrix 0,-1,0,1,0,0,0,0,1 --from blender --to gltf --json
  printf '0,0,0,1\\n0,0.7071068,0,0.7071068\\n' | putar convert --stdin --from gltf --to unity --as quat

Inputs are read in the --from frame (engine-specific inputs such as --unity-euler are in their
engine's frame). Unity, Unreal and Source angles are always degrees; other angles are radians unless
--degrees is given. Matrices are 9 numbers row by row (a rotation acting on column vectors);
one more than 1e-3 from orthonormal is rejected unless --nearest is given.
With --stdin (or -), each line holds one rotation in the --stdin-as form (default quat), numbers
separated by commas and/or spaces (CSV); empty lines and lines starting with # are skipped, and a
first line with letters is taken as a CSV header.";

#[derive(Parser, Debug)]
#[command(name = "putar", version, about = ABOUT, after_help = AFTER_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Read one rotation in any representation and engine frame; print it in another.
    #[command(after_help = CONVERT_AFTER_HELP)]
    Convert(Box<ConvertArgs>),
}

#[derive(Args, Debug)]
struct ConvertArgs {
    /// Quaternion x,y,z,w (normalized here).
    #[arg(long, value_name = "X,Y,Z,W", allow_hyphen_values = true, group = "input")]
    quat: Option<String>,
    /// Quaternion scalar first: w,x,y,z.
    #[arg(long, value_name = "W,X,Y,Z", allow_hyphen_values = true, group = "input")]
    wxyz: Option<String>,
    /// Euler angles a,b,c in the --seq convention.
    #[arg(long, value_name = "A,B,C", allow_hyphen_values = true, group = "input")]
    euler: Option<String>,
    /// Unity Euler angles x,y,z in degrees (Quaternion.Euler: z, then x, then y).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, group = "input")]
    unity_euler: Option<String>,
    /// Unreal FRotator pitch,yaw,roll in degrees.
    #[arg(long, value_name = "PITCH,YAW,ROLL", allow_hyphen_values = true, group = "input")]
    unreal_rotator: Option<String>,
    /// Source QAngle pitch,yaw,roll in degrees.
    #[arg(long, value_name = "PITCH,YAW,ROLL", allow_hyphen_values = true, group = "input")]
    source_qangle: Option<String>,
    /// Godot Euler angles x,y,z (order from --order, default YXZ).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, group = "input")]
    godot_euler: Option<String>,
    /// Blender rotation mode (XYZ … ZYX, x applied first for XYZ) and angles x,y,z.
    #[arg(long, num_args = 2, value_names = ["MODE", "X,Y,Z"], allow_hyphen_values = true, group = "input")]
    blender_euler: Option<Vec<String>>,
    /// Axis x,y,z and angle (radians, or degrees with --degrees).
    #[arg(long, value_name = "X,Y,Z,ANGLE", allow_hyphen_values = true, group = "input")]
    axis_angle: Option<String>,
    /// Rotation vector x,y,z (axis × angle; radians, or degrees with --degrees).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, group = "input")]
    rotvec: Option<String>,
    /// 3×3 rotation matrix, 9 numbers row by row.
    #[arg(long, value_name = "M00,M01,...,M22", allow_hyphen_values = true, group = "input")]
    matrix: Option<String>,
    /// Read many rotations from stdin, one per line (see --stdin-as).
    #[arg(long, group = "input")]
    stdin: bool,
    /// `-` reads from stdin, like --stdin.
    #[arg(value_name = "-", hide = true)]
    dash: Option<String>,

    /// Form of each stdin line.
    #[arg(long, value_enum, default_value_t = Form::Quat, value_name = "FORM")]
    stdin_as: Form,
    /// Euler sequence of --euler input and euler output: "XYZ" intrinsic, "xyz" extrinsic, also proper ones such as ZXZ.
    #[arg(long, value_name = "SEQ")]
    seq: Option<String>,
    /// Euler sequence for the euler output (default: --seq, else XYZ).
    #[arg(long, value_name = "SEQ")]
    out_seq: Option<String>,
    /// Axis order for Godot (default YXZ), Blender (default XYZ) and three.js (default XYZ) angles.
    #[arg(long, value_name = "ORDER")]
    order: Option<String>,
    /// Angles of --euler, --godot-euler, --blender-euler, --axis-angle, --rotvec (in and out) are in degrees.
    #[arg(long)]
    degrees: bool,
    /// Accept any matrix with positive determinant and use its nearest rotation.
    #[arg(long)]
    nearest: bool,
    /// Engine frame of the input: unity, unreal, godot, blender, gltf, maya, 3dsmax, source, bevy, threejs.
    #[arg(long, value_name = "ENGINE")]
    from: Option<String>,
    /// Engine frame of the output (default: the input frame).
    #[arg(long, value_name = "ENGINE")]
    to: Option<String>,
    /// Print only this representation.
    #[arg(long = "as", value_enum, value_name = "FORM")]
    as_form: Option<Form>,
    /// Machine-readable output: one JSON object per rotation (JSON Lines for --stdin), with
    /// "frame", "degrees" (the unit of angles other than Unity's and Unreal's) and one key per
    /// representation.
    #[arg(long)]
    json: bool,
    /// Digits after the decimal point in text output.
    #[arg(long, default_value_t = 6, value_name = "N")]
    precision: usize,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Form {
    /// Quaternion x,y,z,w.
    Quat,
    /// Quaternion w,x,y,z.
    Wxyz,
    /// 3×3 matrix, row by row.
    Matrix,
    /// Axis and angle.
    AxisAngle,
    /// Rotation vector.
    Rotvec,
    /// Euler angles in --out-seq / --seq.
    Euler,
    /// Unity Quaternion.Euler angles (degrees).
    UnityEuler,
    /// Unreal FRotator pitch, yaw, roll (degrees).
    #[value(alias = "unreal-rotator")]
    Rotator,
    /// Source QAngle pitch, yaw, roll (degrees).
    SourceQangle,
    /// Godot Euler angles in --order (default YXZ).
    GodotEuler,
    /// Blender Euler angles in --order (default XYZ).
    BlenderEuler,
    /// three.js Euler angles in --order (default XYZ).
    ThreejsEuler,
}

/// A user-facing error: printed as `error: …`, exit status 2.
struct CliError(String);

type Res<T> = Result<T, CliError>;

fn fail<T>(msg: impl Into<String>) -> Res<T> {
    Err(CliError(msg.into()))
}

fn parse_numbers(arg: &str, text: &str, expected: usize, names: &str) -> Res<Vec<f64>> {
    let parts: Vec<&str> =
        text.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty()).collect();
    if parts.len() != expected {
        return fail(format!("{arg} expects {expected} numbers ({names}), got {}", parts.len()));
    }
    parts
        .iter()
        .map(|p| match p.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            Ok(_) => fail(format!("{arg}: \"{p}\" is not a finite number")),
            Err(_) => fail(format!("{arg}: \"{p}\" is not a number")),
        })
        .collect()
}

fn parse_frame(arg: &str, s: &str) -> Res<Frame> {
    s.parse::<Frame>().map_err(|e| CliError(format!("{arg}: {}", reason(&e))))
}

fn parse_seq(arg: &str, s: &str) -> Res<EulerSeq> {
    s.parse::<EulerSeq>().map_err(|e| CliError(format!("{arg}: {}", reason(&e))))
}

fn parse_order(arg: &str, s: &str) -> Res<EulerOrder> {
    s.parse::<EulerOrder>().map_err(|e| CliError(format!("{arg}: {}", reason(&e))))
}

fn reason(e: &putar::Error) -> String {
    match e {
        putar::Error::Parse { reason, .. } => reason.clone(),
        other => other.to_string(),
    }
}

/// The options that say how to read and print numbers.
struct Ctx {
    degrees: bool,
    nearest: bool,
    seq: Option<EulerSeq>,
    out_seq: EulerSeq,
    order: Option<EulerOrder>,
    precision: usize,
}

impl Ctx {
    fn angle_in(&self, a: f64) -> f64 {
        if self.degrees {
            a.to_radians()
        } else {
            a
        }
    }
    fn angle_out(&self, a: f64) -> f64 {
        if self.degrees {
            a.to_degrees()
        } else {
            a
        }
    }
    fn unit(&self) -> &'static str {
        if self.degrees {
            "degrees"
        } else {
            "radians"
        }
    }
}

/// A parsed rotation and the engine frame its input form implies (if any).
fn read_rotation(
    form: Form,
    arg: &str,
    text: &str,
    mode: Option<&str>,
    ctx: &Ctx,
) -> Res<(DQuat, Option<Frame>)> {
    let v3 = |names: &str| -> Res<DVec3> {
        let n = parse_numbers(arg, text, 3, names)?;
        Ok(DVec3::new(n[0], n[1], n[2]))
    };
    Ok(match form {
        Form::Quat | Form::Wxyz => {
            let names = if form == Form::Quat { "x,y,z,w" } else { "w,x,y,z" };
            let n = parse_numbers(arg, text, 4, names)?;
            let q = if form == Form::Quat {
                DQuat::from_xyzw(n[0], n[1], n[2], n[3])
            } else {
                DQuat::from_wxyz(n[0], n[1], n[2], n[3])
            };
            match q.try_normalize() {
                Ok(q) => (q, None),
                Err(_) => {
                    return fail(format!(
                        "{arg}: the quaternion is zero; a rotation needs a non-zero quaternion"
                    ))
                }
            }
        }
        Form::Euler => {
            let Some(seq) = ctx.seq else {
                return fail(format!(
                    "{arg} needs --seq (for example --seq ZXY for intrinsic or --seq zxy for extrinsic)"
                ));
            };
            let n = parse_numbers(arg, text, 3, "a,b,c")?;
            (DQuat::from_euler(seq, [ctx.angle_in(n[0]), ctx.angle_in(n[1]), ctx.angle_in(n[2])]), None)
        }
        Form::UnityEuler => {
            let v = v3("x,y,z degrees")?;
            (unity::euler(v.x, v.y, v.z), Some(Frame::UNITY))
        }
        Form::Rotator => {
            let v = v3("pitch,yaw,roll degrees")?;
            (Rotator::new(v.x, v.y, v.z).to_quat(), Some(Frame::UNREAL))
        }
        Form::SourceQangle => {
            let v = v3("pitch,yaw,roll degrees")?;
            (QAngle::new(v.x, v.y, v.z).to_quat(), Some(Frame::SOURCE))
        }
        Form::GodotEuler | Form::BlenderEuler | Form::ThreejsEuler => {
            let order = match mode {
                Some(m) if form == Form::BlenderEuler => Some(parse_order(arg, m)?),
                _ => ctx.order,
            };
            let (engine, _) = per_axis_engine(form, order).expect("a per-axis engine form");
            let v = v3("x,y,z")?;
            let v = DVec3::new(ctx.angle_in(v.x), ctx.angle_in(v.y), ctx.angle_in(v.z));
            (engine.from_euler(v), engine_of(form))
        }
        Form::AxisAngle => {
            let n = parse_numbers(arg, text, 4, "x,y,z,angle")?;
            let axis = DVec3::new(n[0], n[1], n[2]);
            match DQuat::try_from_axis_angle(axis, ctx.angle_in(n[3])) {
                Ok(q) => (q, None),
                Err(_) => return fail(format!("{arg}: the axis is zero; a rotation axis must be non-zero")),
            }
        }
        Form::Rotvec => {
            let v = v3("x,y,z")?;
            (DQuat::from_rotation_vector(v * ctx.angle_in(1.0)), None)
        }
        Form::Matrix => {
            let n = parse_numbers(arg, text, 9, "9 entries row by row")?;
            let m = DMat3::from_rows([[n[0], n[1], n[2]], [n[3], n[4], n[5]], [n[6], n[7], n[8]]]);
            let det = m.determinant();
            if det <= 0.0 {
                return fail(format!(
                    "{arg} is not a rotation matrix: determinant {det} is not positive (a reflection or singular matrix)"
                ));
            }
            if ctx.nearest {
                match DQuat::from_mat3_nearest(&m) {
                    Ok(q) => (q, None),
                    Err(e) => return fail(format!("{arg}: {e}")),
                }
            } else {
                const TOL: f64 = 1e-3;
                match DQuat::try_from_mat3_with_tolerance(&m, TOL) {
                    Ok(q) => (q, None),
                    Err(_) => {
                        return fail(format!(
                            "{arg} is not a rotation matrix: it is {:.3e} away from orthonormal (max |MᵀM − I|, tolerance {TOL:e}); pass --nearest to use the nearest rotation",
                            m.orthonormality_error()
                        ))
                    }
                }
            }
        }
    })
}

fn frame_desc(f: Option<Frame>) -> String {
    match f {
        None => "none (engine-free numbers)".to_string(),
        Some(f) => format!(
            "{} ({}-handed, up {}, forward {}, right {})",
            f.name,
            if f.handedness() == putar::Handedness::Left { "left" } else { "right" },
            f.up,
            f.forward,
            f.right
        ),
    }
}

/// One output value: a labelled list of numbers, or a list with extra fields.
struct Out {
    key: &'static str,
    label: String,
    values: Vec<f64>,
    extra: Vec<(&'static str, String)>,
}

fn engine_of(form: Form) -> Option<Frame> {
    match form {
        Form::UnityEuler => Some(Frame::UNITY),
        Form::Rotator => Some(Frame::UNREAL),
        Form::SourceQangle => Some(Frame::SOURCE),
        Form::GodotEuler => Some(Frame::GODOT),
        Form::BlenderEuler => Some(Frame::BLENDER),
        Form::ThreejsEuler => Some(Frame::THREEJS),
        _ => None,
    }
}

/// The core's run-time engine Euler convention for the per-axis (x, y, z) engine forms, and the
/// order it uses (`order`, or the engine's default); `None` for every other form.
fn per_axis_engine(form: Form, order: Option<EulerOrder>) -> Option<(EngineEuler, EulerOrder)> {
    let (make, default): (fn(EulerOrder) -> EngineEuler, EulerOrder) = match form {
        Form::GodotEuler => (EngineEuler::Godot, godot::DEFAULT_ORDER),
        Form::BlenderEuler => (EngineEuler::Blender, blender::DEFAULT_MODE),
        Form::ThreejsEuler => (EngineEuler::ThreeJs, threejs::DEFAULT_ORDER),
        _ => return None,
    };
    let order = order.unwrap_or(default);
    Some((make(order), order))
}

fn flag_name(form: Form) -> &'static str {
    match form {
        Form::Quat => "quat",
        Form::Wxyz => "wxyz",
        Form::Matrix => "matrix",
        Form::AxisAngle => "axis-angle",
        Form::Rotvec => "rotvec",
        Form::Euler => "euler",
        Form::UnityEuler => "unity-euler",
        Form::Rotator => "rotator",
        Form::SourceQangle => "source-qangle",
        Form::GodotEuler => "godot-euler",
        Form::BlenderEuler => "blender-euler",
        Form::ThreejsEuler => "threejs-euler",
    }
}

fn render(form: Form, q: DQuat, ctx: &Ctx) -> Out {
    let q = q.canonical();
    let unit = ctx.unit();
    let mk = |key, label: String, values: Vec<f64>| Out { key, label, values, extra: vec![] };
    match form {
        Form::Quat => mk("quat", "quat (x, y, z, w)".into(), q.to_array().to_vec()),
        Form::Wxyz => mk("wxyz", "wxyz (w, x, y, z)".into(), q.to_wxyz_array().to_vec()),
        Form::Matrix => {
            let r = q.to_mat3().to_rows();
            mk("matrix", "matrix (row by row)".into(), r.iter().flatten().copied().collect())
        }
        Form::AxisAngle => {
            let (axis, angle) = q.to_axis_angle();
            mk(
                "axis_angle",
                format!("axis-angle (x, y, z, angle {unit})"),
                vec![axis.x, axis.y, axis.z, ctx.angle_out(angle)],
            )
        }
        Form::Rotvec => {
            let r = q.to_rotation_vector() * ctx.angle_out(1.0);
            mk("rotvec", format!("rotvec ({unit})"), r.to_array().to_vec())
        }
        Form::Euler => {
            let seq = ctx.out_seq;
            let (a, lock) = q.to_euler(seq);
            let kind = if seq.is_intrinsic() { "intrinsic" } else { "extrinsic" };
            let mut o = mk(
                "euler",
                format!("euler {seq} ({kind}, {unit}{})", if lock { ", gimbal lock" } else { "" }),
                a.iter().map(|&v| ctx.angle_out(v)).collect(),
            );
            o.extra = vec![("seq", format!("\"{seq}\"")), ("gimbal_lock", lock.to_string())];
            o
        }
        Form::UnityEuler => {
            let e = unity::euler_angles(q);
            mk("unity_euler", "unity euler (x, y, z degrees)".into(), e.to_array().to_vec())
        }
        Form::Rotator => {
            let r = Rotator::from_quat(q);
            mk(
                "unreal_rotator",
                "unreal rotator (pitch, yaw, roll degrees)".into(),
                vec![r.pitch, r.yaw, r.roll],
            )
        }
        Form::SourceQangle => {
            let a = QAngle::from_quat(q);
            mk(
                "source_qangle",
                "source qangle (pitch, yaw, roll degrees)".into(),
                vec![a.pitch, a.yaw, a.roll],
            )
        }
        Form::GodotEuler | Form::BlenderEuler | Form::ThreejsEuler => {
            let (engine, order) = per_axis_engine(form, ctx.order).expect("a per-axis engine form");
            let (key, name) = match form {
                Form::GodotEuler => ("godot_euler", "godot"),
                Form::BlenderEuler => ("blender_euler", "blender"),
                _ => ("threejs_euler", "three.js"),
            };
            let v = engine.to_euler(q);
            let mut o = mk(
                key,
                format!("{name} euler {order} (x, y, z {unit})"),
                v.to_array().iter().map(|&a| ctx.angle_out(a)).collect(),
            );
            o.extra = vec![("order", format!("\"{order}\""))];
            o
        }
    }
}

fn clean(v: f64) -> f64 {
    if v == 0.0 {
        0.0
    } else {
        v
    }
}

/// Fixed-point text without a "-0.000" for values that round to zero.
fn fixed(v: f64, precision: usize) -> String {
    let s = format!("{:.*}", precision, clean(v));
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => s,
    }
}

fn text_numbers(values: &[f64], precision: usize) -> String {
    values.iter().map(|&v| fixed(v, precision)).collect::<Vec<_>>().join(", ")
}

fn json_numbers(values: &[f64]) -> String {
    let inner = values.iter().map(|&v| format!("{}", clean(v))).collect::<Vec<_>>().join(",");
    format!("[{inner}]")
}

fn json_out(o: &Out) -> String {
    if o.key == "matrix" {
        let rows: Vec<String> = o.values.chunks(3).map(json_numbers).collect();
        return format!("[{}]", rows.join(","));
    }
    if o.extra.is_empty() {
        return json_numbers(&o.values);
    }
    let mut s = format!("{{\"angles\":{}", json_numbers(&o.values));
    for (k, v) in &o.extra {
        let _ = write!(s, ",\"{k}\":{v}");
    }
    s.push('}');
    s
}

/// Everything the command prints for one rotation already in the output frame.
fn print_one(q: DQuat, forms: &[Form], target: Option<Frame>, ctx: &Ctx, json: bool, batch: bool) -> String {
    let outs: Vec<Out> = forms.iter().map(|&f| render(f, q, ctx)).collect();
    if json {
        let mut s = String::from("{");
        let frame = match target {
            Some(f) => format!("\"{}\"", f.name),
            None => "null".into(),
        };
        // Unity and Unreal angles are always degrees; this flag is for every other angle.
        let _ = write!(s, "\"frame\":{frame},\"degrees\":{}", ctx.degrees);
        for o in &outs {
            let _ = write!(s, ",\"{}\":{}", o.key, json_out(o));
        }
        s.push('}');
        return s;
    }
    if forms.len() == 1 {
        let o = &outs[0];
        if batch {
            return o
                .values
                .iter()
                .map(|&v| format!("{:.*}", ctx.precision, clean(v)))
                .collect::<Vec<_>>()
                .join(",");
        }
        if o.key == "matrix" {
            return o.values.chunks(3).map(|r| text_numbers(r, ctx.precision)).collect::<Vec<_>>().join("\n");
        }
        return text_numbers(&o.values, ctx.precision);
    }
    let mut s = format!("frame: {}\n", frame_desc(target));
    for o in &outs {
        if o.key == "matrix" {
            let _ = writeln!(s, "{}:", o.label);
            for r in o.values.chunks(3) {
                let _ = writeln!(s, "  {}", text_numbers(r, ctx.precision));
            }
        } else {
            let _ = writeln!(s, "{}: {}", o.label, text_numbers(&o.values, ctx.precision));
        }
    }
    s.pop();
    s
}

fn run(cli: Cli) -> Res<()> {
    let Command::Convert(a) = cli.command;
    let a = *a;
    let seq = a.seq.as_deref().map(|s| parse_seq("--seq", s)).transpose()?;
    let out_seq = match a.out_seq.as_deref() {
        Some(s) => parse_seq("--out-seq", s)?,
        None => seq.unwrap_or(EulerSeq::XYZ),
    };
    let order = a.order.as_deref().map(|s| parse_order("--order", s)).transpose()?;
    let ctx = Ctx { degrees: a.degrees, nearest: a.nearest, seq, out_seq, order, precision: a.precision };
    let from = a.from.as_deref().map(|s| parse_frame("--from", s)).transpose()?;
    let to = a.to.as_deref().map(|s| parse_frame("--to", s)).transpose()?;

    let stdin = a.stdin || a.dash.is_some();
    if let Some(d) = &a.dash {
        if d != "-" {
            return fail(format!(
                "unexpected argument \"{d}\"; use - (or --stdin) to read rotations from stdin"
            ));
        }
    }
    // The single input, as (form, flag, text, blender mode).
    let single: Option<(Form, &'static str, String, Option<String>)> = if let Some(t) = a.quat {
        Some((Form::Quat, "--quat", t, None))
    } else if let Some(t) = a.wxyz {
        Some((Form::Wxyz, "--wxyz", t, None))
    } else if let Some(t) = a.euler {
        Some((Form::Euler, "--euler", t, None))
    } else if let Some(t) = a.unity_euler {
        Some((Form::UnityEuler, "--unity-euler", t, None))
    } else if let Some(t) = a.unreal_rotator {
        Some((Form::Rotator, "--unreal-rotator", t, None))
    } else if let Some(t) = a.source_qangle {
        Some((Form::SourceQangle, "--source-qangle", t, None))
    } else if let Some(t) = a.godot_euler {
        Some((Form::GodotEuler, "--godot-euler", t, None))
    } else if let Some(mut v) = a.blender_euler {
        let t = v.pop().unwrap_or_default();
        let m = v.pop();
        Some((Form::BlenderEuler, "--blender-euler", t, m))
    } else if let Some(t) = a.axis_angle {
        Some((Form::AxisAngle, "--axis-angle", t, None))
    } else if let Some(t) = a.rotvec {
        Some((Form::Rotvec, "--rotvec", t, None))
    } else if let Some(t) = a.matrix {
        Some((Form::Matrix, "--matrix", t, None))
    } else {
        None
    };
    if single.is_some() && stdin {
        return fail("give either one rotation or --stdin, not both");
    }
    let (in_form, in_flag) = match &single {
        Some((f, flag, _, _)) => (*f, *flag),
        None if stdin => (a.stdin_as, "--stdin-as"),
        None => {
            return fail(
                "convert needs a rotation: one of --quat, --wxyz, --euler, --unity-euler, --unreal-rotator, --source-qangle, --godot-euler, --blender-euler, --axis-angle, --rotvec, --matrix, or --stdin",
            )
        }
    };

    // Frames: engine-specific inputs carry their engine's frame.
    let implied = engine_of(in_form);
    let from = match (implied, from) {
        (Some(e), Some(f)) if e != f => {
            let flag = if stdin { format!("--stdin-as {}", flag_name(in_form)) } else { in_flag.to_string() };
            return fail(format!("{flag} is in {}'s frame; it conflicts with --from {}", e.name, f.name));
        }
        (Some(e), _) => Some(e),
        (None, f) => f,
    };
    if to.is_some() && from.is_none() {
        let flag = if stdin { format!("--stdin-as {}", flag_name(in_form)) } else { in_flag.to_string() };
        return fail(format!(
            "--to {} needs --from <engine>: a {flag} input has no frame of its own",
            to.map(|f| f.name).unwrap_or_default()
        ));
    }
    let target = to.or(from);
    let change = match (from, target) {
        (Some(f), Some(t)) => f.to(t),
        _ => putar::FrameChange::IDENTITY,
    };

    let forms: Vec<Form> = match a.as_form {
        Some(f) => {
            if let (Some(e), Some(t)) = (engine_of(f), target) {
                if e != t {
                    return fail(format!(
                        "--as {} gives {}'s angles; the output frame is {} (use --to {})",
                        flag_name(f),
                        e.name,
                        t.name,
                        e.name
                    ));
                }
            }
            vec![f]
        }
        None => {
            let mut v =
                vec![Form::Quat, Form::Wxyz, Form::Matrix, Form::AxisAngle, Form::Rotvec, Form::Euler];
            match target {
                Some(t) if t == Frame::UNITY => v.push(Form::UnityEuler),
                Some(t) if t == Frame::UNREAL => v.push(Form::Rotator),
                Some(t) if t == Frame::SOURCE => v.push(Form::SourceQangle),
                Some(t) if t == Frame::GODOT => v.push(Form::GodotEuler),
                Some(t) if t == Frame::BLENDER => v.push(Form::BlenderEuler),
                Some(t) if t == Frame::THREEJS => v.push(Form::ThreejsEuler),
                _ => {}
            }
            v
        }
    };

    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let emit = |out: &mut std::io::StdoutLock, s: String| -> Res<()> {
        writeln!(out, "{s}").map_err(|e| CliError(format!("cannot write output: {e}")))
    };
    if let Some((form, flag, text, mode)) = single {
        let (q, _) = read_rotation(form, flag, &text, mode.as_deref(), &ctx)?;
        return emit(&mut out, print_one(change.quat(q), &forms, target, &ctx, a.json, false));
    }
    let stdin = std::io::stdin();
    let mut first = true;
    let mut printed_block = false;
    for (i, line) in stdin.lock().lines().enumerate() {
        let line = line.map_err(|e| CliError(format!("cannot read stdin: {e}")))?;
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let header = first && t.chars().any(|c| c.is_ascii_alphabetic() && !matches!(c, 'e' | 'E'));
        first = false;
        if header {
            continue;
        }
        let arg = format!("stdin line {}", i + 1);
        let (q, _) = read_rotation(in_form, &arg, t, None, &ctx)?;
        let s = print_one(change.quat(q), &forms, target, &ctx, a.json, true);
        if !a.json && forms.len() > 1 && printed_block {
            emit(&mut out, String::new())?;
        }
        printed_block = true;
        emit(&mut out, s)?;
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError(msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(2)
        }
    }
}
