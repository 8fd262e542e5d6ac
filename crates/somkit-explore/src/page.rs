//! The page itself: a template with the style, the script and the data put inline, so
//! that the file needs nothing but a browser (no network, no other file).

use crate::error::{ExploreError, Result};

const TEMPLATE: &str = include_str!("../page/explore.html");
const STYLE: &str = include_str!("../page/explore.css");
const SCRIPT: &str = include_str!("../page/explore.js");

/// The template's places, in the order they appear in it.
const MARKERS: [&str; 4] = ["{{title}}", "/*{{style}}*/", "{{data}}", "/*{{script}}*/"];

/// The page with `title` and the page data `json` (a JSON object).
pub(crate) fn html(title: &str, json: &str) -> Result<String> {
    let parts = [
        escape_html(title),
        STYLE.into(),
        json_in_script(json),
        SCRIPT.into(),
    ];
    let mut out =
        String::with_capacity(TEMPLATE.len() + parts.iter().map(String::len).sum::<usize>());
    let mut rest = TEMPLATE;
    for (marker, part) in MARKERS.iter().zip(&parts) {
        let (before, after) = rest.split_once(marker).ok_or(ExploreError::InvalidOption {
            what: "page template",
            reason: format!("{marker} is missing"),
        })?;
        out.push_str(before);
        out.push_str(part);
        rest = after;
    }
    out.push_str(rest);
    Ok(out)
}

/// JSON that can sit inside a `<script>` element: `<` occurs only inside strings, where
/// `\u003c` means the same, so no `</script>` or `<!--` can end the element early.
fn json_in_script(json: &str) -> String {
    json.replace('<', "\\u003c")
}

fn escape_html(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_data_cannot_close_its_script() {
        let page = html("a <b> & c", r#"{"t":"</script><!--"}"#).unwrap();
        assert!(page.contains("<title>a &lt;b&gt; &amp; c</title>"));
        assert!(page.contains(r#"{"t":"\u003c/script>\u003c!--"}"#));
        assert!(!page.contains("{{"));
    }
}
