//! Writes modelDescription.xml from the variable table and packs the FMU archive.
//!
//! `package_fmu model-description <out.xml>`
//! `package_fmu pack <escooter.so> <static dir> <out.fmu>`
//! `package_fmu variables-markdown` (the README's variable list)

use std::fs;
use std::io::Write;
use std::path::Path;

use escooter::fmi2::documentation::{variables_html, variables_markdown};
use escooter::fmi2::model_description::{model_description, MODEL_IDENTIFIER};
use zip::write::SimpleFileOptions;

fn add_dir(
    zip: &mut zip::ZipWriter<fs::File>,
    dir: &Path,
    prefix: &str,
    opts: SimpleFileOptions,
) -> std::io::Result<()> {
    let mut entries: Vec<_> = fs::read_dir(dir)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name()); // deterministic archive
    for e in entries {
        let name = format!("{prefix}{}", e.file_name().to_string_lossy());
        if e.file_type()?.is_dir() {
            add_dir(zip, &e.path(), &format!("{name}/"), opts)?;
        } else if name.ends_with(".html") {
            // The variable list is generated from the variable table.
            let page =
                fs::read_to_string(e.path())?.replace("<!-- VARIABLES -->", &variables_html());
            zip.start_file(name, opts)?;
            zip.write_all(page.as_bytes())?;
        } else {
            zip.start_file(name, opts)?;
            zip.write_all(&fs::read(e.path())?)?;
        }
    }
    Ok(())
}

fn pack(so: &Path, static_dir: &Path, out: &Path) -> std::io::Result<()> {
    if let Some(parent) = out.parent() {
        fs::create_dir_all(parent)?;
    }
    let mut zip = zip::ZipWriter::new(fs::File::create(out)?);
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    zip.start_file("modelDescription.xml", opts)?;
    zip.write_all(model_description().as_bytes())?;
    zip.start_file(format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), opts)?;
    zip.write_all(&fs::read(so)?)?;
    add_dir(&mut zip, static_dir, "", opts)?;
    zip.finish()?;
    Ok(())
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
