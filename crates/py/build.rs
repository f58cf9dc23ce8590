//! The extension finds libtorch in the torch wheel of the venv it is
//! installed into: `site-packages/aec/_aec.*.so` looks in
//! `site-packages/torch/lib`, so nothing has to be exported by hand.

fn main() {
    println!("cargo::rustc-link-arg-cdylib=-Wl,-rpath,$ORIGIN/../torch/lib");
}
