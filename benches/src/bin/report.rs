//! Writes docs/benchmarks.md from criterion's results (target/criterion/**/new/*.json).
//!
//! Run after `cargo bench -p putar-benches` (both are what `make bench` does):
//! `cargo run --release -p putar-benches --bin report [criterion-dir] [output]`.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One criterion result: the time of one iteration in the fastest of criterion's samples (each
/// sample is the mean of many iterations), and elements per iteration.
///
/// The fastest sample, not criterion's median: this VM has machine-wide slow spells of seconds
/// (a memset of the same bytes slows from 0.84 to 1.2 ns per element with them), and criterion
/// measures one library after another, so a median compares libraries measured in different
/// spells; interference only ever adds time, and the fastest sample is the one least touched
/// by it, for every library alike.
#[derive(Clone, Copy, Debug)]
struct Sample {
    fastest_ns: f64,
    elements: f64,
}

impl Sample {
    fn per_element(self) -> f64 {
        self.fastest_ns / self.elements
    }
}

/// The per-iteration time of the fastest sample in criterion's sample.json.
fn fastest_iteration_ns(sample: &serde_json::Value) -> Option<f64> {
    let iters = sample["iters"].as_array()?;
    let times = sample["times"].as_array()?;
    iters
        .iter()
        .zip(times)
        .filter_map(|(i, t)| Some(t.as_f64()? / i.as_f64()?))
        .filter(|t| t.is_finite() && *t > 0.0)
        .min_by(|a, b| a.total_cmp(b))
}

type Results = BTreeMap<String, BTreeMap<String, Sample>>;

fn collect(dir: &Path, out: &mut Results) {
    let Ok(entries) = fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let p = e.path();
        if !p.is_dir() {
            continue;
        }
        let new = p.join("new");
        let (bj, sj) = (new.join("benchmark.json"), new.join("sample.json"));
        if bj.is_file() && sj.is_file() {
            if let (Ok(b), Ok(samples)) = (fs::read_to_string(&bj), fs::read_to_string(&sj)) {
                let b: serde_json::Value = serde_json::from_str(&b).expect("benchmark.json is JSON");
                let samples: serde_json::Value = serde_json::from_str(&samples).expect("sample.json is JSON");
                let group = b["group_id"].as_str().unwrap_or_default().to_string();
                // `<library>@<round>`: the single-operation groups measure each library in
                // interleaved rounds; a library's time is its fastest sample in any round.
                let id = b["function_id"].as_str().unwrap_or_default();
                let func = id.split_once('@').map_or(id, |(lib, _round)| lib).to_string();
                let elements = b["throughput"]["Elements"].as_f64().unwrap_or(1.0);
                let fastest_ns = fastest_iteration_ns(&samples).expect("sample.json has iters and times");
                let entry =
                    out.entry(group).or_default().entry(func).or_insert(Sample { fastest_ns, elements });
                entry.fastest_ns = entry.fastest_ns.min(fastest_ns);
            }
        } else {
            collect(&p, out);
        }
    }
}

fn fmt_ns(ns: f64) -> String {
    if ns >= 1e6 {
        format!("{:.2} ms", ns / 1e6)
    } else if ns >= 1e3 {
        format!("{:.2} µs", ns / 1e3)
    } else if ns >= 10.0 {
        format!("{:.1} ns", ns)
    } else {
        format!("{:.2} ns", ns)
    }
}

fn command_output(cmd: &str, args: &[&str]) -> String {
    Command::new(cmd)
        .args(args)
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into())
}

fn cpu_model() -> String {
    let info = fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let model = info
        .lines()
        .find(|l| l.starts_with("model name"))
        .and_then(|l| l.split(':').nth(1))
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|| "unknown".into());
    let cores = info.lines().filter(|l| l.starts_with("processor")).count();
    let flags = info.lines().find(|l| l.starts_with("flags")).unwrap_or_default();
    let simd: Vec<&str> = ["sse2", "sse4_1", "avx", "avx2", "fma", "avx512f"]
        .into_iter()
        .filter(|f| flags.split_whitespace().any(|x| x == *f))
        .collect();
    format!("{model}, {cores} logical CPUs, {}", simd.join(" "))
}

const SINGLE_PEERS: [&str; 4] = ["glam", "nalgebra", "cgmath", "ultraviolet"];
const SINGLE_OPS: [&str; 15] = [
    "product",
    "rotate_vector",
    "inverse",
    "normalize",
    "slerp",
    "nlerp",
    "to_mat3",
    "from_mat3",
    "from_euler",
    "to_euler",
    "from_to",
    "from_unit_vectors",
    "from_axis_angle",
    "to_axis_angle",
    "fast_slerp",
];
const BATCH_PEERS: [&str; 4] = ["glam", "nalgebra", "cgmath", "ultraviolet"];
const BATCH_OPS: [&str; 5] = ["rotate_one", "rotate_each", "mul_pairs", "slerp_pairs", "to_mat3"];

/// Bytes read plus written per element by each batch kernel (f32).
fn batch_bytes(op: &str) -> f64 {
    match op {
        "rotate_one" => 24.0,
        "rotate_each" => 40.0,
        "mul_pairs" | "slerp_pairs" => 48.0,
        "to_mat3" => 52.0,
        _ => f64::NAN,
    }
}

/// The multi-threaded copy of a 16M group: its function id is `copy_<N>threads`; returns N
/// and the sample.
fn threaded_copy(g: &BTreeMap<String, Sample>) -> Option<(usize, Sample)> {
    g.iter().find_map(|(name, s)| {
        let n = name.strip_prefix("copy_")?.strip_suffix("threads")?.parse().ok()?;
        Some((n, *s))
    })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let crit = args.get(1).map(PathBuf::from).unwrap_or_else(|| root.join("target/criterion"));
    let out_path = args.get(2).map(PathBuf::from).unwrap_or_else(|| root.join("docs/benchmarks.md"));
    let mut res = Results::new();
    collect(&crit, &mut res);
    if res.is_empty() {
        eprintln!("no criterion results under {}; run `cargo bench -p putar-benches` first", crit.display());
        std::process::exit(1);
    }

    let mut md = String::new();
    let mut behind: Vec<String> = Vec::new();
    let date = command_output("date", &["-u", "+%Y-%m-%d %H:%M UTC"]);
    let _ = writeln!(md, "# Benchmarks: putar against glam, nalgebra, cgmath and ultraviolet\n");
    let _ = writeln!(
        md,
        "Generated by `make bench` (criterion, then `cargo run --release -p putar-benches --bin report`); \
         do not edit by hand.\n"
    );
    let _ = writeln!(md, "- Date: {date}");
    let _ = writeln!(md, "- CPU: {}", cpu_model());
    let _ = writeln!(md, "- Compiler: {}", command_output("rustc", &["--version"]));
    let _ =
        writeln!(md, "- putar batch backend chosen at run time: `{}`", putar::batch::Backend::best().name());
    let _ = writeln!(
        md,
        "- Settings: each time is the fastest of criterion's samples (each sample the mean of many \
         iterations). Single operations: every library measured in 3 interleaved rounds (library after \
         library, then again), each 0.1 s warm-up and 0.4 s measurement in 10 samples. Batch kernels: 3 rounds of \
         all the 1,024-element groups, then 3 of the 16M ones (each library and copy reference 0.1 s \
         warm-up and 10 samples in 0.3 s, 0.5 s for 16M, per round). The machine is a shared 2-core VM with \
         machine-wide slow spells lasting seconds, and criterion measures one library after another: the \
         rounds spread each library over the group's time and the fastest sample is the one least touched \
         by interference, for every library alike (criterion's own medians are in target/criterion). \
         Compare the ratios, which come from the same run.\n"
    );
    let _ = writeln!(
        md,
        "Ratio = peer time / putar time: above 1 putar is faster, below 1 putar is behind (marked **bold**).\n"
    );

    for prec in ["f32", "f64"] {
        let _ = writeln!(md, "## Single operations, {prec}\n");
        let _ = writeln!(
            md,
            "Time per operation (4,096 different black-boxed inputs per iteration, the iteration time divided by 4,096).\n"
        );
        let mut head = String::from("| operation | putar |");
        let mut sep = String::from("|---|---:|");
        for p in SINGLE_PEERS {
            let _ = write!(head, " {p} | ratio |");
            sep.push_str("---:|---:|");
        }
        let _ = writeln!(md, "{head}\n{sep}");
        for op in SINGLE_OPS {
            let Some(g) = res.get(&format!("single_{prec}/{op}")) else { continue };
            if op == "fast_slerp" {
                continue;
            }
            let Some(p) = g.get("putar") else { continue };
            let pt = p.per_element();
            let mut row = format!("| {op} | {} |", fmt_ns(pt));
            for peer in SINGLE_PEERS {
                match g.get(peer) {
                    Some(s) => {
                        let r = s.per_element() / pt;
                        if r < 1.0 {
                            let _ = write!(row, " {} | **{r:.2}** |", fmt_ns(s.per_element()));
                            behind.push(format!(
                                "single {prec} `{op}`: putar {} vs {peer} {} (ratio {r:.2}){}",
                                fmt_ns(pt),
                                fmt_ns(s.per_element()),
                                row_note(op, peer).map(|why| format!(": {why}")).unwrap_or_default()
                            ));
                        } else {
                            let _ = write!(row, " {} | {r:.2} |", fmt_ns(s.per_element()));
                        }
                    }
                    None => row.push_str(" — | — |"),
                }
            }
            let _ = writeln!(md, "{row}");
        }
        if let Some(g) = res.get(&format!("single_{prec}/fast_slerp")) {
            if let (Some(f), Some(e)) = (g.get("putar_fast"), g.get("putar_exact")) {
                let _ = writeln!(
                    md,
                    "\nputar fast slerp {} vs exact slerp {}: {:.2}× the speed.",
                    fmt_ns(f.per_element()),
                    fmt_ns(e.per_element()),
                    e.per_element() / f.per_element()
                );
            }
        }
        let _ = writeln!(md);
    }

    let mut targets: Vec<String> = Vec::new();
    // (size label, precision, group prefix, ultraviolet's wide type and its lane count)
    let tables = [
        ("1024", "f32", "batch_1024", "ultraviolet_x8", "`Rotor3x8`/`Vec3x8`", 8),
        ("16M", "f32", "batch_16M", "ultraviolet_x8", "`Rotor3x8`/`Vec3x8`", 8),
        ("1024", "f64", "batch_f64_1024", "ultraviolet_x4", "`DRotor3x4`/`DVec3x4`", 4),
    ];
    for (label, prec, prefix, wide, wide_types, wide_lanes) in tables {
        if !res.keys().any(|k| k.starts_with(&format!("{prefix}/"))) {
            continue;
        }
        let big = label == "16M";
        let xw = format!("x{wide_lanes}");
        // Threads of the split copy (rayon's pool, the one putar's `rayon` feature uses).
        let threads = res
            .iter()
            .filter(|(k, _)| k.starts_with(&format!("{prefix}/")))
            .find_map(|(_, g)| threaded_copy(g).map(|(n, _)| n));
        let _ = writeln!(md, "## Batch kernels, {prec}, {label} elements\n");
        let _ = writeln!(
            md,
            "Time per element. putar runs `putar::batch` (putar_scalar: the same functions on the scalar \
             path); peers run a plain loop over their own types; {wide} uses its wide \
             {wide_types} types ({wide_lanes} lanes per value). \"vs loop\" is the fastest plain peer loop / putar; \
             \"vs {xw}\" is {wide} / putar.{}\n",
            if big {
                match threads {
                    Some(n) => format!(
                        " putar runs with its `rayon` feature, which splits these slices across {n} threads \
                         (the peers' loops run on one). \"copy\" is a `copy_from_slice` on one thread, \
                         \"copy ×{n}\" the same copy split into {n} equal pieces copied in parallel on the \
                         same thread pool; both move the bytes the kernel reads plus writes. \"of copy ×{n}\" \
                         is putar's traffic per second as a fraction of the {n}-thread copy's: the 80% target \
                         is judged against it (same thread count as putar); \"of copy ×1\" is the fraction of \
                         the single-thread copy, for reference.{}",
                        copy_algorithm_note()
                    ),
                    None => " \"of copy\" is putar's traffic (bytes read + written) per second as a fraction of a \
                         `copy_from_slice` moving the same number of bytes in the same run."
                        .to_string(),
                }
            } else {
                String::new()
            }
        );
        let mut head = String::from("| kernel | putar | putar_scalar |");
        let mut sep = String::from("|---|---:|---:|");
        for p in BATCH_PEERS {
            let _ = write!(head, " {p} |");
            sep.push_str("---:|");
        }
        let _ = write!(head, " {wide} | vs loop | vs {xw} |");
        sep.push_str("---:|---:|---:|");
        if big {
            match threads {
                Some(n) => {
                    let _ = write!(head, " copy | copy ×{n} | of copy ×{n} | of copy ×1 | GB/s |");
                    sep.push_str("---:|---:|---:|---:|---:|");
                }
                None => {
                    head.push_str(" copy | of copy | GB/s |");
                    sep.push_str("---:|---:|---:|");
                }
            }
        }
        let _ = writeln!(md, "{head}\n{sep}");
        for op in BATCH_OPS {
            let Some(g) = res.get(&format!("{prefix}/{op}")) else { continue };
            let Some(p) = g.get("putar") else { continue };
            let pt = p.per_element();
            let cell =
                |name: &str| g.get(name).map(|s| fmt_ns(s.per_element())).unwrap_or_else(|| "—".into());
            let mut row = format!("| {op} | {} | {} |", fmt_ns(pt), cell("putar_scalar"));
            let mut best_loop = f64::INFINITY;
            let mut best_name = "";
            for peer in BATCH_PEERS {
                let _ = write!(row, " {} |", cell(peer));
                if let Some(s) = g.get(peer) {
                    if s.per_element() < best_loop {
                        best_loop = s.per_element();
                        best_name = peer;
                    }
                }
            }
            let vs_loop = best_loop / pt;
            let x8 = g.get(wide).map(|s| s.per_element() / pt);
            let _ = write!(
                row,
                " {} | {} | {} |",
                cell(wide),
                if vs_loop < 2.0 { format!("**{vs_loop:.2}**") } else { format!("{vs_loop:.2}") },
                x8.map(|r| if r < 1.0 { format!("**{r:.2}**") } else { format!("{r:.2}") })
                    .unwrap_or_else(|| "—".into())
            );
            if x8.is_some_and(|r| r < 1.0) {
                behind.push(format!(
                    "batch {prec} {label} `{op}`: behind {wide} (ratio {:.2})",
                    x8.unwrap_or(0.0)
                ));
            }
            if vs_loop < 1.0 {
                behind.push(format!(
                    "batch {prec} {label} `{op}`: behind {best_name}'s loop (ratio {vs_loop:.2})"
                ));
            }
            if !big {
                targets.push(format!(
                    "- {} batch {prec} {label} `{op}` ≥ 2× the fastest peer loop ({best_name}): {vs_loop:.2}×",
                    if vs_loop >= 2.0 { "PASS" } else { "FAIL" }
                ));
            }
            if big {
                let copy = g.get("copy").map(|s| s.per_element());
                let bytes = batch_bytes(op);
                let gbs = bytes / pt;
                // Each copy moved the same bytes per element as the kernel, so time ratios are
                // bandwidth ratios.
                match (threads, copy) {
                    (Some(n), _) => {
                        let mt = threaded_copy(g).filter(|(k, _)| *k == n).map(|(_, s)| s.per_element());
                        let pct = |c: Option<f64>| c.map(|c| format!("{:.0}%", 100.0 * c / pt));
                        let _ = write!(
                            row,
                            " {} | {} | {} | {} | {gbs:.1} |",
                            copy.map(fmt_ns).unwrap_or_else(|| "—".into()),
                            mt.map(fmt_ns).unwrap_or_else(|| "—".into()),
                            pct(mt).unwrap_or_else(|| "—".into()),
                            pct(copy).unwrap_or_else(|| "—".into()),
                        );
                        if let Some(c) = mt {
                            let frac = c / pt;
                            targets.push(format!(
                                "- {} batch {prec} 16M `{op}` ≥ 80% of copy bandwidth ({n} threads, as putar): {:.0}% \
                                 (of the 1-thread copy: {})",
                                if frac >= 0.8 { "PASS" } else { "FAIL" },
                                frac * 100.0,
                                pct(copy).unwrap_or_else(|| "—".into())
                            ));
                        } else {
                            targets.push(format!(
                                "- FAIL batch {prec} 16M `{op}` ≥ 80% of copy bandwidth: no {n}-thread copy measured in this group"
                            ));
                        }
                    }
                    (None, Some(c)) => {
                        let frac = c / pt;
                        let _ = write!(row, " {} | {:.0}% | {gbs:.1} |", fmt_ns(c), frac * 100.0);
                        targets.push(format!(
                            "- {} batch {prec} 16M `{op}` ≥ 80% of copy bandwidth: {:.0}%",
                            if frac >= 0.8 { "PASS" } else { "FAIL" },
                            frac * 100.0
                        ));
                    }
                    (None, None) => row.push_str(" — | — | — |"),
                }
            }
            let _ = writeln!(md, "{row}");
        }
        if let Some(g) = res.get(&format!("{prefix}/slerp_pairs")) {
            if let (Some(f), Some(p)) = (g.get("putar_fast"), g.get("putar")) {
                let _ = writeln!(
                    md,
                    "\n`slerp_fast_pairs` (trig-free fast slerp): {} per element, {:.2}× the speed of `slerp_pairs`.",
                    fmt_ns(f.per_element()),
                    p.per_element() / f.per_element()
                );
            }
        }
        let _ = writeln!(md);
    }

    // Single-op targets: no slower than glam on any row; faster than nalgebra and cgmath.
    for prec in ["f32", "f64"] {
        for op in SINGLE_OPS {
            let Some(g) = res.get(&format!("single_{prec}/{op}")) else { continue };
            let Some(p) = g.get("putar") else { continue };
            for (peer, strict) in [("glam", false), ("nalgebra", true), ("cgmath", true)] {
                if let Some(s) = g.get(peer) {
                    let r = s.per_element() / p.per_element();
                    let ok = if strict { r > 1.0 } else { r >= 1.0 };
                    if !ok {
                        targets.push(format!(
                            "- FAIL single {prec} `{op}` {} {peer}: ratio {r:.2}",
                            if strict { "faster than" } else { "no slower than" }
                        ));
                    }
                }
            }
        }
    }

    // DESIGN.md: fast slerp at a third of exact slerp's cost or less.
    for prec in ["f32", "f64"] {
        if let Some(g) = res.get(&format!("single_{prec}/fast_slerp")) {
            if let (Some(f), Some(e)) = (g.get("putar_fast"), g.get("putar_exact")) {
                let speed = e.per_element() / f.per_element();
                targets.push(format!(
                    "- {} single {prec} `slerp_fast` ≥ 3× the speed of exact `slerp`: {speed:.2}×",
                    if speed >= 3.0 { "PASS" } else { "FAIL" }
                ));
            }
        }
    }
    let _ = writeln!(md, "## Targets\n");
    let _ = writeln!(
        md,
        "Single operations: no slower than glam, faster than nalgebra and cgmath (only failures listed). \
         Batch: ≥ 2× the fastest peer loop at 1,024 elements, ≥ 80% of copy bandwidth at 16M \
         (against the copy on as many threads as putar used). Fast slerp: ≥ 3× the speed of exact slerp.\n"
    );
    if targets.iter().all(|t| t.starts_with("- PASS")) {
        let _ = writeln!(md, "All single-operation rows meet their targets.\n");
    }
    for t in &targets {
        let _ = writeln!(md, "{t}");
    }
    let _ = writeln!(md, "\n## Rows where putar is behind a peer\n");
    if behind.is_empty() {
        let _ = writeln!(md, "None in this run.");
    }
    for b in &behind {
        let _ = writeln!(md, "- {b}");
    }

    if let Some(dir) = out_path.parent() {
        fs::create_dir_all(dir).expect("create docs dir");
    }
    fs::write(&out_path, md).expect("write report");
    println!("wrote {} ({} groups)", out_path.display(), res.len());
}

/// Rows where the peer computes something weaker than putar does, or where the benchmark
/// favours the peer's method, so the time is not a like-for-like comparison (the accuracy
/// figures are in docs/accuracy.md).
fn row_note(op: &str, peer: &str) -> Option<&'static str> {
    match (op, peer) {
        ("from_to", "glam" | "ultraviolet") => Some(
            "putar's `from_to_rotation` takes vectors of any length (it normalises: two square roots and a \
             division); glam's and ultraviolet's require unit vectors. The like-for-like row is \
             `from_unit_vectors`",
        ),
        ("inverse", "glam") => Some(
            "glam's `inverse` is the conjugate (unit quaternions only), so glam is timed with conjugate / \
             length², which overflows or divides by zero for |q| below ~1e-19 or above ~1e19 (f32); putar's \
             inverse is the same conjugate and division behind a range check (one predicted branch) that \
             rescales out there",
        ),
        ("nlerp", "nalgebra") => {
            Some("nalgebra's nlerp does not turn to the shorter arc when the dot product is negative; putar's does")
        }
        ("nlerp", "cgmath") => Some(
            "cgmath turns to the shorter arc with a branch on the sign of the dot product; the benchmark cycles \
             the same 4,096 inputs, whose branch pattern a predictor can learn. putar's turn is branch-free",
        ),
        _ => None,
    }
}

/// Which memcpy the copy reference ran. glibc streams a copy past the cache (64-byte
/// non-temporal stores, the fastest way to move large arrays here) only above a size threshold
/// derived from the cache sizes (~120 MB on this machine); rotate_one's two 100 MB pieces fall
/// below it and would be copied through the cache, a slower reference than the other rows get.
/// `make bench` lowers the threshold for the bench process so every row is judged against the
/// same streaming copy.
fn copy_algorithm_note() -> String {
    match std::env::var("GLIBC_TUNABLES") {
        Ok(v) if v.contains("x86_non_temporal_threshold") => format!(
            " The copies ran with `GLIBC_TUNABLES={v}` (set by `make bench`): glibc's memcpy streams every \
             piece past the cache, the same algorithm on every row (by default it would copy rotate_one's \
             100 MB pieces through the cache, a slower reference)."
        ),
        _ => " GLIBC_TUNABLES was not set: pieces below glibc's non-temporal threshold (~120 MB here, so \
              rotate_one's) were copied through the cache, a slower reference than the other rows'."
            .to_string(),
    }
}
