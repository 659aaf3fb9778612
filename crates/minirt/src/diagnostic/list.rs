//! [`Diagnostics`]: the problems the stages find while reading one scene,
//! kept up to a bound and counted beyond it, so that no file, however
//! wrong, makes the list grow without limit.

use super::{Diagnostic, Severity};

/// How many diagnostics a [`SceneError`](super::SceneError) lists; the rest are only counted,
/// so a wrong file (a binary, a 1M-line typo) cannot flood the terminal.
pub const MAX_LISTED_DIAGNOSTICS: usize = 50;

/// How many diagnostics the stages keep while reading a scene (more than
/// are listed, so that sorting by position still finds the first ones of a
/// file whose problems were found out of order); the rest are only counted,
/// so memory stays bounded whatever the file.
pub const MAX_KEPT_DIAGNOSTICS: usize = 2000;

/// The problems found while reading a scene: the first
/// [`MAX_KEPT_DIAGNOSTICS`] kept, the others counted by severity.
#[derive(Debug, Clone, Default)]
pub struct Diagnostics {
    kept: Vec<Diagnostic>,
    dropped: Counts,
}

/// Numbers of errors and warnings.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// Errors.
    pub errors: usize,
    /// Warnings.
    pub warnings: usize,
}

impl Counts {
    pub(super) fn add(&mut self, severity: Severity) {
        match severity {
            Severity::Error => self.errors += 1,
            Severity::Warning => self.warnings += 1,
        }
    }

    /// Errors and warnings together.
    pub fn total(&self) -> usize {
        self.errors + self.warnings
    }
}

impl Diagnostics {
    /// No problem found yet.
    pub fn new() -> Self {
        Diagnostics::default()
    }

    /// Records `diagnostic` (kept, or only counted once enough are kept).
    pub fn push(&mut self, diagnostic: Diagnostic) {
        if self.kept.len() < MAX_KEPT_DIAGNOSTICS {
            self.kept.push(diagnostic);
        } else {
            self.dropped.add(diagnostic.severity);
        }
    }

    /// Records every diagnostic of `later` (found after all of these), in
    /// its order: the same list and counts as if they had been pushed here
    /// one by one. (`later` dropped only diagnostics beyond its own first
    /// [`MAX_KEPT_DIAGNOSTICS`], which would not be kept here either.)
    pub fn append(&mut self, later: Diagnostics) {
        let Diagnostics { kept, dropped } = later;
        self.extend(kept);
        self.dropped.errors += dropped.errors;
        self.dropped.warnings += dropped.warnings;
    }

    /// Errors and warnings found so far, kept or not.
    pub fn counts(&self) -> Counts {
        let mut counts = self.dropped;
        for diagnostic in &self.kept {
            counts.add(diagnostic.severity);
        }
        counts
    }

    /// Errors found so far, kept or not.
    pub fn error_count(&self) -> usize {
        self.counts().errors
    }

    /// True when no problem was found.
    pub fn is_empty(&self) -> bool {
        self.kept.is_empty() && self.dropped.total() == 0
    }

    /// How many problems were found, kept or not.
    pub fn len(&self) -> usize {
        self.kept.len() + self.dropped.total()
    }

    /// The kept diagnostics, in the order they were found.
    pub fn as_slice(&self) -> &[Diagnostic] {
        &self.kept
    }

    /// The kept diagnostics.
    pub fn iter(&self) -> std::slice::Iter<'_, Diagnostic> {
        self.kept.iter()
    }

    /// The first [`MAX_LISTED_DIAGNOSTICS`] by position (file-wide ones
    /// first), and the counts of all the others.
    pub fn into_listed(mut self) -> (Vec<Diagnostic>, Counts) {
        self.kept.sort_by_key(Diagnostic::scene_position);
        let mut omitted = self.dropped;
        if self.kept.len() > MAX_LISTED_DIAGNOSTICS {
            for diagnostic in self.kept.drain(MAX_LISTED_DIAGNOSTICS..) {
                omitted.add(diagnostic.severity);
            }
        }
        (self.kept, omitted)
    }
}

impl Extend<Diagnostic> for Diagnostics {
    fn extend<I: IntoIterator<Item = Diagnostic>>(&mut self, diagnostics: I) {
        for diagnostic in diagnostics {
            self.push(diagnostic);
        }
    }
}
