//! Replays an input script (see `putar_wasm::script`) on the demo natively and prints the
//! final state as JSON. The browser test runs the same script in the page and compares.
//!
//!     cargo run --release -p putar-wasm --example replay -- script.txt   (or - for stdin)

use std::io::Read as _;

use putar_wasm::script;

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_else(|| "-".to_string());
    let text = if arg == "-" {
        let mut s = String::new();
        if let Err(e) = std::io::stdin().read_to_string(&mut s) {
            eprintln!("replay: cannot read stdin: {e}");
            std::process::exit(2);
        }
        s
    } else {
        match std::fs::read_to_string(&arg) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("replay: cannot read {arg}: {e}");
                std::process::exit(2);
            }
        }
    };
    let commands = match script::parse(&text) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("replay: {e}");
            std::process::exit(2);
        }
    };
    let demo = script::run(&commands);
    let q = demo.camera_orientation();
    let t = demo.target_orientation();
    let p = demo.camera_position();
    let c = demo.character_position();
    let unity = putar::convention::unity::euler_angles(putar_wasm::engines::unity_camera(q));
    let unreal = putar::convention::unreal::Rotator::from_quat(putar_wasm::engines::unreal_camera(q));
    println!(
        "{{\"quat\":[{:e},{:e},{:e},{:e}],\"target\":[{:e},{:e},{:e},{:e}],\"position\":[{:e},{:e},{:e}],\
         \"character\":[{:e},{:e},{:e}],\"distance\":{:e},\"time\":{:e},\"eulerMode\":{},\
         \"unity\":[{:e},{:e},{:e}],\"unreal\":[{:e},{:e},{:e}]}}",
        q.x,
        q.y,
        q.z,
        q.w,
        t.x,
        t.y,
        t.z,
        t.w,
        p.x,
        p.y,
        p.z,
        c.x,
        c.y,
        c.z,
        demo.distance(),
        demo.time(),
        demo.swing() == putar_wasm::demo::Swing::NaiveEuler,
        unity.x,
        unity.y,
        unity.z,
        unreal.pitch,
        unreal.yaw,
        unreal.roll
    );
}
