//! A small Markdown builder (for `REPORT.md`).

use crate::table::Table;

/// Markdown text built section by section.
#[derive(Debug, Clone, Default)]
pub struct Markdown {
    text: String,
}

impl Markdown {
    pub fn new() -> Self {
        Self::default()
    }

    /// A heading of `level` (1 = title).
    pub fn heading(&mut self, level: usize, text: &str) -> &mut Self {
        self.text
            .push_str(&format!("{} {text}\n\n", "#".repeat(level.clamp(1, 6))));
        self
    }

    pub fn para(&mut self, text: &str) -> &mut Self {
        self.text.push_str(text.trim());
        self.text.push_str("\n\n");
        self
    }

    pub fn bullets<S: AsRef<str>>(&mut self, items: impl IntoIterator<Item = S>) -> &mut Self {
        for i in items {
            self.text.push_str(&format!("- {}\n", i.as_ref()));
        }
        self.text.push('\n');
        self
    }

    pub fn table(&mut self, t: &Table) -> &mut Self {
        self.text.push_str(&t.markdown());
        self.text.push('\n');
        self
    }

    /// An embedded picture at a path relative to the document.
    pub fn image(&mut self, alt: &str, path: &str) -> &mut Self {
        self.text.push_str(&format!("![{alt}]({path})\n\n"));
        self
    }

    /// Several pictures side by side (one line, each `width` pixels wide).
    pub fn images<S: AsRef<str>>(&mut self, items: &[(S, String)], width: u32) -> &mut Self {
        for (alt, path) in items {
            let alt = alt.as_ref();
            self.text.push_str(&format!(
                "<img src=\"{path}\" alt=\"{alt}\" width=\"{width}\"> "
            ));
        }
        self.text.push_str("\n\n");
        self
    }

    /// The Markdown written so far.
    pub fn finish(&self) -> &str {
        &self.text
    }
}
