//! Message shaping: every message for the user is one line of readable
//! length, however long the value it quotes.
//!
//! A scenario file may hold a string of a megabyte, or a key or table name
//! as long; a message that repeats it in full is a megabyte long. The
//! functions here collapse whitespace to single spaces and cut long parts to
//! a prefix followed by `… (N more characters)`:
//!
//! * a quoted part (between backquotes or double quotes) of more than
//!   [`MAX_QUOTED`] characters;
//! * a run of more than [`MAX_RUN`] characters without a space; a path (a
//!   run with a `/` or `\`) is cut only beyond [`MAX_PATH_RUN`] characters,
//!   and keeps its head and its tail.
//!
//! [`cap`] cuts a whole line to a maximum length.

use std::borrow::Cow;

/// Longest quoted value kept whole, in characters.
pub const MAX_QUOTED: usize = 60;
/// Longest run of characters without a space kept whole.
pub const MAX_RUN: usize = 100;
/// Longest path (a run with a `/` or `\`) kept whole.
pub const MAX_PATH_RUN: usize = 200;
/// Characters kept at the start of a cut value.
const KEEP: usize = 40;
/// Characters kept at each end of a cut path.
const KEEP_PATH: usize = 60;

/// A number for a message, exact and short: as Rust writes it from 1e-4
/// to 1e6 (and 0), else in exponent form, so that `1e-300` or `1e308`
/// read from a file is not written out as 300 digits: `-22000`, `0.5`,
/// `1e308`, `5e-324`.
pub fn number(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-4..1e6).contains(&a) || !a.is_finite() {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A number for a message with `decimals` decimals, as `{:.N}` writes it
/// from 1e-4 to 1e6 (and 0), else in exponent form with `decimals`
/// decimals (`1.0000e308`).
pub fn fixed(v: f64, decimals: usize) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-4..1e6).contains(&a) || !a.is_finite() {
        format!("{v:.decimals$}")
    } else {
        format!("{v:.decimals$e}")
    }
}

/// `s` quoted for a message: between backquotes, or, when it holds a
/// backquote itself, between double quotes with `"` and `\` escaped as
/// Rust writes a string literal, so that [`one_line`] finds where the
/// quoted value ends (and cuts it if long) whatever it holds.
pub fn quote(s: &str) -> String {
    if s.contains('`') {
        format!("{s:?}")
    } else {
        format!("`{s}`")
    }
}

/// `s` cut to its first `keep` characters followed by `… (N more
/// characters)` when it has more than `max` characters; else `s`.
pub fn cut(s: &str, max: usize, keep: usize) -> Cow<'_, str> {
    let n = s.chars().count();
    if n <= max {
        return Cow::Borrowed(s);
    }
    let keep = keep.min(max);
    let head: String = s.chars().take(keep).collect();
    Cow::Owned(format!("{head}… ({} more characters)", n - keep))
}

/// `s` cut in the middle when it has more than `max` characters: its first
/// and last characters are kept (for paths, whose file name is at the end).
pub fn cut_middle(s: &str, max: usize) -> Cow<'_, str> {
    let n = s.chars().count();
    if n <= max {
        return Cow::Borrowed(s);
    }
    let keep = KEEP_PATH.min(max / 2);
    let head: String = s.chars().take(keep).collect();
    let tail: String = s.chars().skip(n - keep).collect();
    Cow::Owned(format!("{head}…({} characters)…{tail}", n - 2 * keep))
}

/// `s` on one line, with long quoted parts and long runs cut (see the
/// [module documentation](self)).
pub fn one_line(s: &str) -> String {
    let collapsed = s.split_whitespace().collect::<Vec<_>>().join(" ");
    let quoted = cut_quoted(&collapsed);
    quoted
        .split(' ')
        .map(|w| if w.contains(['/', '\\']) { cut_middle(w, MAX_PATH_RUN) } else { cut(w, MAX_RUN, 2 * KEEP) })
        .collect::<Vec<_>>()
        .join(" ")
}

/// `s` cut to at most `max` characters, followed by `… (N more
/// characters)` when longer.
pub fn cap(s: &str, max: usize) -> Cow<'_, str> {
    cut(s, max, max)
}

/// Cuts every quoted part of more than [`MAX_QUOTED`] characters.
fn cut_quoted(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = String::with_capacity(s.len().min(4096));
    let mut i = 0;
    let mut plain = 0; // start of the text not yet copied
    while i < bytes.len() {
        let q = bytes[i];
        if q != b'`' && q != b'"' {
            i += 1;
            continue;
        }
        // The closing quote; inside double quotes a backslash escapes.
        let mut j = i + 1;
        while j < bytes.len() && bytes[j] != q {
            j += if q == b'"' && bytes[j] == b'\\' { 2 } else { 1 };
        }
        if j >= bytes.len() {
            break; // unbalanced: the rest is plain text
        }
        // i and j are ASCII quotes, so both are character boundaries.
        let inner = &s[i + 1..j];
        let n = inner.chars().count();
        if n > MAX_QUOTED {
            out.push_str(&s[plain..=i]);
            out.extend(inner.chars().take(KEEP));
            out.push('…');
            out.push(q as char);
            out.push_str(&format!(" ({} more characters)", n - KEEP));
            plain = j + 1;
        }
        i = j + 1;
    }
    out.push_str(&s[plain..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_text_is_unchanged_but_put_on_one_line() {
        assert_eq!(
            one_line("unknown field `masss_kg`,\n  expected `mass_kg`"),
            "unknown field `masss_kg`, expected `mass_kg`"
        );
        assert_eq!(one_line("got \"abc\""), "got \"abc\"");
    }

    #[test]
    fn a_long_quoted_value_is_cut_with_a_count() {
        let v = "x".repeat(1_000_000);
        let m = one_line(&format!("invalid type: string \"{v}\", expected f64"));
        assert!(m.len() < 200, "{m}");
        assert!(m.starts_with("invalid type: string \"xxxx"), "{m}");
        assert!(m.contains("…\" (999960 more characters), expected f64"), "{m}");
        let spaced = "a b ".repeat(100);
        let m = one_line(&format!("unknown variant `{spaced}`, expected `on_deck`"));
        assert!(m.len() < 150 && m.ends_with("expected `on_deck`"), "{m}");
    }

    #[test]
    fn escaped_quotes_and_unicode_do_not_confuse_the_cut() {
        let v = format!("\"{}\\\"{}\"", "é".repeat(50), "ü".repeat(50));
        let m = one_line(&format!("got {v} here"));
        assert!(m.starts_with("got \"éé") && m.ends_with("(62 more characters) here"), "{m}");
        // An unbalanced quote leaves the rest as plain text.
        assert_eq!(one_line("a ` b"), "a ` b");
    }

    #[test]
    fn long_runs_are_cut_and_paths_keep_their_file_name() {
        let m = one_line(&format!("key {} is bad", "k".repeat(500)));
        assert!(m.len() < 150 && m.ends_with("(420 more characters) is bad"), "{m}");
        let p = format!("/tmp/{}/reference-crane.toml", "d".repeat(300));
        let m = one_line(&format!("in {p})"));
        assert!(m.len() < 180 && m.ends_with("reference-crane.toml)") && m.starts_with("in /tmp/ddd"), "{m}");
        let kept = format!("/tmp/{}/lc1.toml", "d".repeat(150));
        assert_eq!(one_line(&kept), kept);
    }

    #[test]
    fn numbers_are_short_at_any_magnitude() {
        assert_eq!(number(-22000.0), "-22000");
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(1e308), "1e308");
        assert_eq!(number(5e-324), "5e-324");
        assert_eq!(number(1e-300), "1e-300");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(fixed(8.0, 4), "8.0000");
        assert_eq!(fixed(1e308, 4), "1.0000e308");
        assert_eq!(fixed(-2.5e-7, 2), "-2.50e-7");
        // Each exact: read back, the same double.
        for v in [1e308, 5e-324, 1e-300, 0.1 + 0.2, 123456.789] {
            assert_eq!(number(v).parse::<f64>().unwrap(), v);
        }
    }

    #[test]
    fn a_quoted_value_with_backquotes_is_cut_cleanly() {
        assert_eq!(quote("x1"), "`x1`");
        assert_eq!(quote("a`b\"c"), "\"a`b\\\"c\"");
        // A long value with a backquote, in a message with more quoted parts
        // after it: the value is cut, the rest kept whole.
        let v = format!("1`{}", "9".repeat(500));
        let m = one_line(&format!("line 3: {} in column t_s is not a number (named by key `sea.record`)", quote(&v)));
        assert_eq!(
            m,
            format!(
                "line 3: \"1`{}…\" (462 more characters) in column t_s is not a number (named by key `sea.record`)",
                "9".repeat(38)
            )
        );
    }

    #[test]
    fn cap_cuts_a_line() {
        assert_eq!(cap("abcdef", 4), "abcd… (2 more characters)");
        assert_eq!(cap("abc", 4), "abc");
    }
}
