//! Points rosrust's message generator at the `.msg` files in `msg/`, so that
//! building needs no ROS install (a ROS install's own paths, from
//! `CMAKE_PREFIX_PATH`, are searched first).

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("msg");
    println!("cargo:rustc-env=ROSRUST_MSG_PATH={}", dir.display());
    println!("cargo:rerun-if-changed=msg");
}
