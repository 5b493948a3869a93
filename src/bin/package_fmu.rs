//! Writes modelDescription.xml from the variable table and packs the FMU archive.
//!
//! `package_fmu model-description <out.xml>`
//! `package_fmu pack <escooter.so> <static dir> <out.fmu>`
//! `package_fmu variables-markdown` (the table of docs/variables.md)

use std::fs;
use std::path::Path;

use escooter::fmi2::documentation::{fill, variables_markdown, Archive};
use escooter::fmi2::model_description::{model_description, MODEL_IDENTIFIER};
use escooter::packaging::{self, Folder};

fn pack(so: &Path, static_dir: &Path, out: &Path) -> std::io::Result<()> {
    // The documentation page is generated from docs/ and the variable table.
    let page = |text: String| fill(Archive::Fmi2, &text);
    packaging::pack(
        out,
        &model_description(),
        MODEL_IDENTIFIER,
        so,
        &[Folder {
            dir: static_dir,
            prefix: "",
        }],
        &page,
    )
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["model-description", out] => fs::write(out, model_description()),
        ["variables-markdown"] => {
            print!("{}", variables_markdown());
            Ok(())
        }
        ["pack", so, dir, out] => pack(Path::new(so), Path::new(dir), Path::new(out)),
        _ => {
            eprintln!("usage: package_fmu model-description <out.xml> | pack <lib.so> <static dir> <out.fmu>");
            std::process::exit(2);
        }
    };
    if let Err(e) = result {
        eprintln!("package_fmu: {e}");
        std::process::exit(1);
    }
}
