//! What a job did, file by file: the summary and the JSON report.

use serde::Serialize;

/// What became of one file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Made now.
    Rendered,
    /// There already, and up to date.
    Skipped,
    /// Not made: see `error`.
    Failed,
}

/// One file of the job (or a product that could not be read at all: then `path` is empty).
#[derive(Clone, Debug, Serialize)]
pub struct Entry {
    /// The product.
    pub product: String,
    /// The variant, for a model.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub variant: Option<String>,
    /// The turntable frame, for a model's picture.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frame: Option<u32>,
    /// `picture` or `sheet`.
    pub kind: &'static str,
    /// The file.
    pub path: String,
    /// What became of it.
    pub status: Status,
    /// The content key it was made from.
    #[serde(skip_serializing_if = "String::is_empty")]
    pub key: String,
    /// Seconds it took (0 when skipped).
    pub seconds: f64,
    /// Why it failed, located.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// Whether the failure is the input's (a bad model or scene), which trying again will not
    /// mend.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub bad_input: bool,
}

/// The whole job.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Report {
    /// The job file.
    pub job: String,
    /// Where it ran: `local`, or the NATS server's URL.
    pub on: String,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Files made now.
    pub rendered: usize,
    /// Files already up to date.
    pub skipped: usize,
    /// Files (or products) that failed.
    pub failed: usize,
    /// Each file, in the job's order.
    pub entries: Vec<Entry>,
}

impl Report {
    /// Adds `e` to the counts and the list.
    pub fn push(&mut self, e: Entry) {
        match e.status {
            Status::Rendered => self.rendered += 1,
            Status::Skipped => self.skipped += 1,
            Status::Failed => self.failed += 1,
        }
        self.entries.push(e);
    }

    /// One line for the end of the job.
    pub fn summary(&self) -> String {
        format!(
            "{}: {} rendered, {} up to date, {} failed in {:.1} s",
            self.job, self.rendered, self.skipped, self.failed, self.seconds
        )
    }

    /// The failures, one located line each.
    pub fn failures(&self) -> impl Iterator<Item = String> + '_ {
        self.entries.iter().filter(|e| e.status == Status::Failed).map(|e| {
            let what = if e.path.is_empty() { e.product.clone() } else { e.path.clone() };
            format!("{what}: {}", e.error.as_deref().unwrap_or("failed"))
        })
    }
}
