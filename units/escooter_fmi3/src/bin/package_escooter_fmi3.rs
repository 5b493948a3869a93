//! Writes the FMI 3.0 modelDescription.xml and packs target/fmu/escooter-fmi3.fmu
//! (`tools/build-fmu`).
//!
//! `package_escooter_fmi3 model-description <out.xml>`
//! `package_escooter_fmi3 pack <libescooter_fmi3.so> <static dir> <out.fmu>`

use std::fs;
use std::path::Path;

use escooter::fmi2::documentation::{fill, Archive};
use escooter::fmi2::model_description::MODEL_IDENTIFIER;
use escooter::fmi3::scooter::model_description;
use escooter::packaging::{self, Folder};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let result = match args.as_slice() {
        ["model-description", out] => fs::write(out, model_description()),
        ["pack", so, dir, out] => packaging::pack_for(
            "x86_64-linux",
            Path::new(out),
            &model_description(),
            MODEL_IDENTIFIER,
            Path::new(so),
            &[Folder {
                dir: Path::new(dir),
                prefix: "",
            }],
            &|text| fill(Archive::Fmi3, &text),
        ),
        _ => {
            eprintln!("usage: package_escooter_fmi3 model-description <out.xml> | pack <lib.so> <static dir> <out.fmu>");
            std::process::exit(2);
        }
    };
    if let Err(e) = result {
        eprintln!("package_escooter_fmi3: {e}");
        std::process::exit(1);
    }
}
