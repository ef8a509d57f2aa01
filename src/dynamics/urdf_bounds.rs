//! Bounds on URDF input, checked before the text reaches urdf-rs.
//!
//! urdf-rs (through its XML deserialiser) descends recursively into nested elements, so
//! a document nested a few thousand levels deep overflows the stack and aborts the
//! process instead of returning an error. A robot description needs a handful of
//! levels (robot › link › visual › geometry › mesh, a few more in `<gazebo>` blocks);
//! these limits are far above any real file and far below what could take the
//! process down.

use super::UrdfError;

/// The largest URDF document read (bytes): real descriptions are kilobytes to a few
/// megabytes (inline meshes are not URDF).
pub const MAX_URDF_BYTES: usize = 16 << 20;

/// The deepest element nesting accepted.
pub const MAX_URDF_DEPTH: usize = 64;

/// The most `<link>` plus `<joint>` elements accepted (a humanoid with hands has a few
/// hundred).
pub const MAX_URDF_ELEMENTS: usize = 4096;

/// Refuses a document above [`MAX_URDF_BYTES`] or nested deeper than
/// [`MAX_URDF_DEPTH`], naming the line of the first element too deep.
///
/// A single linear scan of the text: comments, CDATA sections, processing instructions
/// and declarations are skipped, quoted attribute values may hold `>`. Malformed XML
/// is left for the parser to report.
pub(crate) fn check_text(xml: &str, file: &str) -> Result<(), UrdfError> {
    if xml.len() > MAX_URDF_BYTES {
        return Err(UrdfError::TooLarge {
            file: file.to_string(),
            bytes: xml.len() as u64,
            limit: MAX_URDF_BYTES as u64,
        });
    }
    let b = xml.as_bytes();
    let mut depth = 0usize;
    // One pass over the `<`s (so the scan ends whatever the text holds); those inside a
    // construct already read (before `resume`) are skipped.
    let mut resume = 0;
    for start in (0..b.len()).filter(|&k| b[k] == b'<') {
        if start < resume {
            continue;
        }
        let rest = &b[start..];
        resume = if rest.starts_with(b"<!--") {
            skip_past(b, start + 4, b"-->")
        } else if rest.starts_with(b"<![CDATA[") {
            skip_past(b, start + 9, b"]]>")
        } else if rest.starts_with(b"<?") {
            skip_past(b, start + 2, b"?>")
        } else if rest.starts_with(b"<!") {
            // A declaration (DOCTYPE, possibly with an internal subset in [ ]).
            // Without a subset it holds no `<`: nothing to skip.
            match memchr(b'[', rest).zip(memchr(b'>', rest)) {
                Some((open, close)) if open < close => skip_past(b, start + open, b"]>"),
                _ => resume,
            }
        } else if rest.starts_with(b"</") {
            // An end tag holds no `<` either.
            depth = depth.saturating_sub(1);
            resume
        } else {
            let (end, self_closing) = tag_end(b, start);
            if !self_closing {
                depth += 1;
                if depth > MAX_URDF_DEPTH {
                    return Err(UrdfError::TooDeep {
                        file: file.to_string(),
                        line: 1 + b[..start].iter().filter(|&&c| c == b'\n').count(),
                        limit: MAX_URDF_DEPTH,
                    });
                }
            }
            end
        };
    }
    Ok(())
}

/// Refuses a parsed robot with more than [`MAX_URDF_ELEMENTS`] links and joints.
pub(crate) fn check_counts(links: usize, joints: usize, file: &str) -> Result<(), UrdfError> {
    let count = links.saturating_add(joints);
    if count > MAX_URDF_ELEMENTS {
        return Err(UrdfError::TooManyElements {
            file: file.to_string(),
            count,
            limit: MAX_URDF_ELEMENTS,
        });
    }
    Ok(())
}

fn memchr(c: u8, b: &[u8]) -> Option<usize> {
    b.iter().position(|&x| x == c)
}

/// The index just past the first `pat` at or after `from` (the end if none).
fn skip_past(b: &[u8], from: usize, pat: &[u8]) -> usize {
    let from = from.min(b.len());
    b[from..]
        .windows(pat.len())
        .position(|w| w == pat)
        .map_or(b.len(), |p| from + p + pat.len())
}

/// The index past the `>` closing the start tag whose `<` is at `start`, and whether the
/// tag is self-closing (`/>`); `>` inside quoted attribute values does not count.
fn tag_end(b: &[u8], start: usize) -> (usize, bool) {
    let mut quote = None;
    for (k, &c) in b.iter().enumerate().skip(start) {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == b'"' || c == b'\'' => quote = Some(c),
            // k > start (b[start] is the `<`), so b[k − 1] is inside the tag.
            None if c == b'>' => return (k + 1, b[k - 1] == b'/'),
            None => {}
        }
    }
    (b.len(), false)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn depth_error(xml: &str) -> Option<usize> {
        match check_text(xml, "t.urdf") {
            Err(UrdfError::TooDeep { line, .. }) => Some(line),
            Err(e) => panic!("{e}"),
            Ok(()) => None,
        }
    }

    fn nested(levels: usize) -> String {
        format!(
            "<robot>\n{}{}</robot>",
            "<a>".repeat(levels),
            "</a>".repeat(levels)
        )
    }

    #[test]
    fn nesting_is_counted_by_open_and_close_tags() {
        // robot + 63 levels = 64: accepted; one more is refused on line 2.
        assert_eq!(depth_error(&nested(MAX_URDF_DEPTH - 1)), None);
        assert_eq!(depth_error(&nested(MAX_URDF_DEPTH)), Some(2));
        // Siblings do not add up: 1000 elements side by side are depth 2.
        assert_eq!(
            depth_error(&format!("<r>{}</r>", "<a></a>".repeat(1000))),
            None
        );
    }

    #[test]
    fn self_closing_tags_comments_cdata_and_quoted_brackets_open_nothing() {
        let flat = [
            "<a/>",
            "<a x='>'/>",
            "<a x=\"/>\"/>",
            "<!-- <a> -->",
            "<![CDATA[<a>]]>",
            "<?pi <a>?>",
            "<!DOCTYPE r [<!ELEMENT a ANY>]>",
        ];
        for piece in flat {
            let xml = format!("<r>{}</r>", piece.repeat(2 * MAX_URDF_DEPTH));
            assert_eq!(depth_error(&xml), None, "{piece}");
        }
        // A quoted '>' does not close the tag early: the tag still opens a level.
        let xml = format!("{}x", "<a b='>'>".repeat(MAX_URDF_DEPTH + 1));
        assert_eq!(depth_error(&xml), Some(1));
    }

    #[test]
    fn skipped_constructs_end_where_they_end() {
        // Each construct after a prefix, then 70 levels: the scan must resume right after
        // the construct (not skip the rest of the document) and find the depth.
        let pieces = [
            "<!-- c -->",
            "<![CDATA[ d ]]>",
            "<?pi x?>",
            "<!DOCTYPE r [<!ELEMENT a ANY>]>",
            "<!DOCTYPE r>",
            "</x>",
        ];
        for piece in pieces {
            let xml = format!(
                "<r>{}{piece}{}[y]>",
                "<x/>".repeat(6),
                "<a>".repeat(MAX_URDF_DEPTH + 5)
            );
            assert_eq!(depth_error(&xml), Some(1), "{piece}");
        }
        // An internal subset is skipped whole, up to its `]>`: an entity whose value
        // holds tags opens nothing.
        let xml = format!(
            "<!DOCTYPE r [<!ENTITY e \"{}\">]><r/>",
            "<a>".repeat(2 * MAX_URDF_DEPTH)
        );
        assert_eq!(depth_error(&xml), None);
        // The size limit is inclusive.
        assert!(check_text(&" ".repeat(MAX_URDF_BYTES), "t.urdf").is_ok());
    }

    #[test]
    fn size_and_element_counts_are_bounded() {
        let big = " ".repeat(MAX_URDF_BYTES + 1);
        assert!(matches!(
            check_text(&big, "t.urdf"),
            Err(UrdfError::TooLarge { bytes, .. }) if bytes == MAX_URDF_BYTES as u64 + 1
        ));
        assert!(check_counts(MAX_URDF_ELEMENTS / 2, MAX_URDF_ELEMENTS / 2, "t").is_ok());
        assert!(matches!(
            check_counts(MAX_URDF_ELEMENTS, 1, "t"),
            Err(UrdfError::TooManyElements { count, .. }) if count == MAX_URDF_ELEMENTS + 1
        ));
    }
}
