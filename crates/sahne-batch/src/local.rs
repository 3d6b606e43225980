//! A job on this machine: product by product, each picture on all threads of the current rayon
//! pool, skipping what is up to date.

use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use sahne_io::ImageFormat;

use crate::job::Job;
use crate::plan::{prepare, Output, Prepared, Sheet};
use crate::report::{Entry, Report, Status};
use crate::state::State;
use crate::task::{build, render, TaskError};

/// What the runner tells as it goes.
pub enum Event<'a> {
    /// `n` more files are known to be in the job (each product adds its own once read).
    Planned(usize),
    /// A file is done with.
    Finished(&'a Entry),
}

/// How to run.
#[derive(Clone, Copy, Debug, Default)]
pub struct RunOptions {
    /// Make every file again, up to date or not.
    pub force: bool,
}

/// Runs `job`, noting what it makes in `state`; `tell` hears of each file as it is done.
pub fn run_local(job: &Job, state: &State, opts: RunOptions, tell: &dyn Fn(Event)) -> Report {
    let start = Instant::now();
    let mut report = Report { job: job.file.clone(), on: "local".into(), ..Default::default() };
    for p in &job.products {
        let mut prepared = match prepare(job, p) {
            Ok(prep) => prep,
            Err(e) => {
                tell(Event::Planned(1));
                let entry = failed_product(&p.name, &e);
                tell(Event::Finished(&entry));
                report.push(entry);
                continue;
            }
        };
        tell(Event::Planned(prepared.outputs.len() + prepared.sheets.len()));
        for i in 0..prepared.outputs.len() {
            let entry = picture(&mut prepared, i, state, opts);
            tell(Event::Finished(&entry));
            report.push(entry);
        }
        for sheet in &prepared.sheets {
            let entry = make_sheet(sheet, state, opts);
            tell(Event::Finished(&entry));
            report.push(entry);
        }
    }
    report.seconds = start.elapsed().as_secs_f64();
    report
}

/// The entry of a product that could not be read.
pub fn failed_product(name: &str, e: &TaskError) -> Entry {
    Entry {
        product: name.to_string(),
        variant: None,
        frame: None,
        kind: "product",
        path: String::new(),
        status: Status::Failed,
        key: String::new(),
        seconds: 0.0,
        error: Some(e.to_string()),
        bad_input: matches!(e, TaskError::Input(_)),
    }
}

/// The entry of a picture, so far without its outcome.
pub fn entry(o: &Output, status: Status) -> Entry {
    let model = o.spec.kind == crate::task::Kind::Model;
    Entry {
        product: o.product.clone(),
        variant: model.then(|| o.variant.clone()),
        frame: model.then_some(o.frame),
        kind: "picture",
        path: o.path.display().to_string(),
        status,
        key: o.key.clone(),
        seconds: 0.0,
        error: None,
        bad_input: false,
    }
}

/// Marks `e` failed by `err`.
pub fn fail(mut e: Entry, err: &TaskError) -> Entry {
    e.status = Status::Failed;
    e.error = Some(err.to_string());
    e.bad_input = matches!(err, TaskError::Input(_));
    e
}

/// Makes picture `i` of a product unless it is up to date.
fn picture(prep: &mut Prepared, i: usize, state: &State, opts: RunOptions) -> Entry {
    let o = &prep.outputs[i];
    if !opts.force && state.is_current(&o.path, &o.key) {
        return entry(o, Status::Skipped);
    }
    let start = Instant::now();
    let made = (|| {
        // a scene file's one picture was built while its files were gathered
        let built = match prep.built.take() {
            Some(b) => b,
            None => build(&o.spec, &prep.bundle, prep.model.clone())?,
        };
        let cancel = AtomicBool::new(false);
        let sums = render(&built, o.spec.shot.noise, None, &cancel)
            .ok_or_else(|| TaskError::Other("the render was cancelled".into()))?;
        save(o, &sums, state)
    })();
    let mut e = entry(o, Status::Rendered);
    e.seconds = start.elapsed().as_secs_f64();
    match made {
        Ok(()) => e,
        Err(err) => fail(e, &err),
    }
}

/// Writes picture `o` from its sums, as its file's format, and notes it in `state`: the one
/// way a picture is written, here and from the farm.
pub fn save(o: &Output, sums: &crate::sums::Sums, state: &State) -> Result<(), TaskError> {
    let bytes = crate::sums::assemble(std::slice::from_ref(sums), image_format(&o.path)?)
        .map_err(TaskError::Other)?;
    write(&o.path, &bytes)?;
    state.record(&o.path, &o.key).map_err(|e| TaskError::Other(format!("the job's state: {e}")))
}

/// The format of an output file, by its name.
pub fn image_format(path: &Path) -> Result<ImageFormat, TaskError> {
    ImageFormat::from_path(&path.to_string_lossy()).ok_or_else(|| {
        TaskError::Input(format!("{}: the output must end in .png or .exr", path.display()))
    })
}

/// Writes `bytes` to `path` whole (making its folder).
pub fn write(path: &Path, bytes: &[u8]) -> Result<(), TaskError> {
    let cannot =
        |e: std::io::Error| TaskError::Other(format!("cannot write {}: {e}", path.display()));
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(cannot)?;
    }
    sahne_io::write_atomically(path, bytes).map_err(cannot)
}

/// Makes a sprite sheet from its frame files, unless it is up to date; it fails when a frame
/// failed.
pub fn make_sheet(sheet: &Sheet, state: &State, opts: RunOptions) -> Entry {
    let mut e = Entry {
        product: sheet.product.clone(),
        variant: Some(sheet.variant.clone()),
        frame: None,
        kind: "sheet",
        path: sheet.path.display().to_string(),
        status: Status::Rendered,
        key: sheet.key.clone(),
        seconds: 0.0,
        error: None,
        bad_input: false,
    };
    if !opts.force && state.is_current(&sheet.path, &sheet.key) {
        e.status = Status::Skipped;
        return e;
    }
    let start = Instant::now();
    let made = (|| {
        if let Some((f, _)) = sheet.frames.iter().find(|(f, k)| !state.is_current(f, k)) {
            return Err(TaskError::Other(format!("its frame {} was not made", f.display())));
        }
        let (png, json) = crate::sheet::compose(sheet).map_err(TaskError::Other)?;
        write(&sheet.path, &png)?;
        write(&sheet.path.with_extension("json"), &json)?;
        state
            .record(&sheet.path, &sheet.key)
            .map_err(|e| TaskError::Other(format!("the job's state: {e}")))
    })();
    e.seconds = start.elapsed().as_secs_f64();
    match made {
        Ok(()) => e,
        Err(err) => fail(e, &err),
    }
}
