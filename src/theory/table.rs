//! The composition-table format of the public database of small categories (SmallCategories):
//! one category per line, an `n×n` matrix `m` (a list of lists) of arrow indices where `m[i][j]`
//! is `i∘j`, or `n` when `i∘j` is undefined.
//!
//! Objects and identities are inferred: an arrow `e` is an identity when `e∘e = e` and it is a
//! two-sided unit for everything it composes with (`m[e][j] ∈ {j, n}` and `m[i][e] ∈ {i, n}`
//! for all `i`, `j`). Each identity is an object; the domain of `f` is the identity `e` with
//! `f∘e = f`, its codomain the identity `e` with `e∘f = f`. A line whose arrows do not have
//! exactly one such identity on each side, or whose table defines a composite for a pair that
//! is not composable, is well-formed but not a category: it is reported as invalid (exit 1),
//! not as a reading error.

use super::{ErrorKind, TheoryError};
use crate::core::explicit::{FiniteCategory, DEFAULT_MAX_PAIRS};
use crate::core::ids::{ArrowId, ObjId};

/// The largest table read (arrows per line).
pub const MAX_TABLE_ARROWS: usize = 10_000;

/// A table line that is well-formed but does not describe a category's structure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NotACategory {
    /// Why.
    pub reason: String,
}

fn syntax(location: &str, message: impl Into<String>) -> TheoryError {
    TheoryError::of(ErrorKind::Syntax, "", location, message)
}

/// One row as read: its cells (an out-of-range or non-integer cell is kept as `usize::MAX`
/// and described in `bad`), or a value that is not a list.
enum Row {
    List(Vec<usize>, Option<(usize, String)>),
    NotList,
}

/// Why reading stopped early (a limit, or a line that is not a list).
enum Stop {
    OutOfTime(usize),
    NotAList,
    TooManyRows,
    RowTooLong(usize),
}

/// Parses one line into a raw `n×n` matrix with entries in `0..=n`.
///
/// The line is read by a typed streaming reader: rows go straight into integer vectors (no
/// generic JSON tree), and reading stops as soon as the table has more than
/// [`MAX_TABLE_ARROWS`] rows or a row more than [`MAX_TABLE_ARROWS`] entries, so memory stays
/// within about 8 bytes per cell of a table within the limit. Within `limits` (a caller that
/// wants none passes `&ReadLimits::unlimited()`, visibly): its deadline and stop flag are looked at every row (an
/// [`ErrorKind::OutOfTime`] error naming the row).
pub fn parse_matrix_with(
    line: &str,
    location: &str,
    limits: &super::ReadLimits,
) -> Result<Vec<Vec<usize>>, TheoryError> {
    if line.starts_with(super::tape::BYTE_ORDER_MARK) {
        return Err(super::tape::byte_order_mark(location));
    }
    let mut stop = None;
    let mut de = serde_json::Deserializer::from_str(line);
    let read = serde::de::DeserializeSeed::deserialize(Rows(&mut stop, limits), &mut de)
        .and_then(|rows| de.end().map(|()| rows));
    let rows = match (read, stop) {
        (_, Some(Stop::OutOfTime(i))) => {
            return Err(TheoryError::of(
                ErrorKind::OutOfTime,
                "",
                location,
                format!("stopped at row {i} of the table"),
            ))
        }
        (_, Some(Stop::NotAList)) => {
            return Err(syntax(
                location,
                "expected a list of rows, found something else",
            ))
        }
        (_, Some(Stop::TooManyRows)) => {
            return Err(syntax(
                location,
                format!(
                    "more than {MAX_TABLE_ARROWS} arrows, above the limit of {MAX_TABLE_ARROWS}"
                ),
            ))
        }
        (_, Some(Stop::RowTooLong(i))) => {
            return Err(syntax(
                location,
                format!(
                    "row {i}: more than {MAX_TABLE_ARROWS} entries (the limit is {MAX_TABLE_ARROWS} arrows)"
                ),
            ))
        }
        (Err(e), None) => {
            return Err(syntax(
                location,
                format!("malformed table (expected a list of lists of integers): {e}"),
            ))
        }
        (Ok(rows), None) => rows,
    };
    let n = rows.len();
    let mut m = Vec::with_capacity(n);
    for (i, r) in rows.into_iter().enumerate() {
        let Row::List(row, bad) = r else {
            return Err(syntax(
                location,
                format!("row {i}: expected a list of integers"),
            ));
        };
        if row.len() != n {
            return Err(syntax(
                location,
                format!(
                    "row {i}: expected {n} entries (the table is square), found {}",
                    row.len()
                ),
            ));
        }
        let out_of_range = |j: usize, x: String| {
            syntax(
                location,
                format!("row {i}, column {j}: expected an arrow index 0..={n}, found {x}"),
            )
        };
        if let Some((j, x)) = bad {
            if let Some(k) = row[..j].iter().position(|&x| x > n) {
                return Err(out_of_range(k, row[k].to_string()));
            }
            return Err(out_of_range(j, x));
        }
        if let Some(j) = row.iter().position(|&x| x > n) {
            return Err(out_of_range(j, row[j].to_string()));
        }
        m.push(row);
    }
    Ok(m)
}

/// The typed reader of a table line: a list of [`Row`]s.
struct Rows<'s>(&'s mut Option<Stop>, &'s super::ReadLimits);

impl<'de> serde::de::DeserializeSeed<'de> for Rows<'_> {
    type Value = Vec<Row>;
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<Vec<Row>, D::Error> {
        d.deserialize_any(self)
    }
}

fn refuse<E: serde::de::Error>(stop: &mut Option<Stop>, why: Stop) -> E {
    *stop = Some(why);
    E::custom("refused")
}

impl<'de> serde::de::Visitor<'de> for Rows<'_> {
    type Value = Vec<Row>;
    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a list of lists of integers")
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<Row>, A::Error> {
        let mut rows = Vec::new();
        loop {
            if rows.len() > MAX_TABLE_ARROWS {
                return Err(refuse(self.0, Stop::TooManyRows));
            }
            if self.1.expired() {
                return Err(refuse(self.0, Stop::OutOfTime(rows.len())));
            }
            match seq.next_element_seed(RowSeed(rows.len(), &mut *self.0))? {
                Some(r) => rows.push(r),
                None => return Ok(rows),
            }
        }
    }
    fn visit_bool<E: serde::de::Error>(self, _: bool) -> Result<Vec<Row>, E> {
        Err(refuse(self.0, Stop::NotAList))
    }
    fn visit_i64<E: serde::de::Error>(self, _: i64) -> Result<Vec<Row>, E> {
        Err(refuse(self.0, Stop::NotAList))
    }
    fn visit_u64<E: serde::de::Error>(self, _: u64) -> Result<Vec<Row>, E> {
        Err(refuse(self.0, Stop::NotAList))
    }
    fn visit_f64<E: serde::de::Error>(self, _: f64) -> Result<Vec<Row>, E> {
        Err(refuse(self.0, Stop::NotAList))
    }
    fn visit_str<E: serde::de::Error>(self, _: &str) -> Result<Vec<Row>, E> {
        Err(refuse(self.0, Stop::NotAList))
    }
    fn visit_unit<E: serde::de::Error>(self) -> Result<Vec<Row>, E> {
        Err(refuse(self.0, Stop::NotAList))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, _: A) -> Result<Vec<Row>, A::Error> {
        Err(refuse(self.0, Stop::NotAList))
    }
}

/// The typed reader of row `.0`.
struct RowSeed<'s>(usize, &'s mut Option<Stop>);

impl<'de> serde::de::DeserializeSeed<'de> for RowSeed<'_> {
    type Value = Row;
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<Row, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> serde::de::Visitor<'de> for RowSeed<'_> {
    type Value = Row;
    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a list of integers")
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Row, A::Error> {
        let mut row = Vec::new();
        let mut bad = None;
        loop {
            if row.len() > MAX_TABLE_ARROWS {
                return Err(refuse(self.1, Stop::RowTooLong(self.0)));
            }
            match seq.next_element::<Cell>()? {
                Some(Cell::Index(x)) => row.push(x),
                Some(Cell::Other(text)) => {
                    if bad.is_none() {
                        bad = Some((row.len(), text));
                    }
                    row.push(usize::MAX);
                }
                None => {
                    row.shrink_to_fit();
                    return Ok(Row::List(row, bad));
                }
            }
        }
    }
    fn visit_bool<E>(self, _: bool) -> Result<Row, E> {
        Ok(Row::NotList)
    }
    fn visit_i64<E>(self, _: i64) -> Result<Row, E> {
        Ok(Row::NotList)
    }
    fn visit_u64<E>(self, _: u64) -> Result<Row, E> {
        Ok(Row::NotList)
    }
    fn visit_f64<E>(self, _: f64) -> Result<Row, E> {
        Ok(Row::NotList)
    }
    fn visit_str<E>(self, _: &str) -> Result<Row, E> {
        Ok(Row::NotList)
    }
    fn visit_unit<E>(self) -> Result<Row, E> {
        Ok(Row::NotList)
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Row, A::Error> {
        use serde::de::IgnoredAny;
        while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
        Ok(Row::NotList)
    }
}

/// A cell: an index (a non-negative integer that fits `usize`), or the JSON of anything else.
enum Cell {
    Index(usize),
    Other(String),
}

impl<'de> serde::Deserialize<'de> for Cell {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Cell, D::Error> {
        d.deserialize_any(CellVisitor)
    }
}

struct CellVisitor;

impl<'de> serde::de::Visitor<'de> for CellVisitor {
    type Value = Cell;
    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("an arrow index")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Cell, E> {
        Ok(Cell::Other(v.to_string()))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Cell, E> {
        Ok(match usize::try_from(v) {
            Ok(x) => Cell::Index(x),
            Err(_) => Cell::Other(v.to_string()),
        })
    }
    fn visit_u64<E>(self, v: u64) -> Result<Cell, E> {
        Ok(match usize::try_from(v) {
            Ok(x) => Cell::Index(x),
            Err(_) => Cell::Other(v.to_string()),
        })
    }
    fn visit_f64<E>(self, v: f64) -> Result<Cell, E> {
        Ok(Cell::Other(
            serde_json::Number::from_f64(v).map_or_else(|| v.to_string(), |n| n.to_string()),
        ))
    }
    fn visit_str<E>(self, v: &str) -> Result<Cell, E> {
        Ok(Cell::Other(format!("{v:?}")))
    }
    fn visit_unit<E>(self) -> Result<Cell, E> {
        Ok(Cell::Other("null".into()))
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Cell, A::Error> {
        while seq.next_element::<serde::de::IgnoredAny>()?.is_some() {}
        Ok(Cell::Other("a list".into()))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Cell, A::Error> {
        use serde::de::IgnoredAny;
        while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
        Ok(Cell::Other("an object".into()))
    }
}

/// Infers the category structure of a matrix. Arrow `i` of the result is arrow `i` of the
/// table; objects are numbered in the order of their identities.
pub fn from_matrix(m: &[Vec<usize>]) -> Result<FiniteCategory, NotACategory> {
    let n = m.len();
    let undefined = n;
    let is_identity = |e: usize| {
        m[e][e] == e
            && (0..n).all(|j| m[e][j] == j || m[e][j] == undefined)
            && (0..n).all(|i| m[i][e] == i || m[i][e] == undefined)
    };
    let identities: Vec<usize> = (0..n).filter(|&e| is_identity(e)).collect();
    let mut object_of = vec![usize::MAX; n];
    for (k, &e) in identities.iter().enumerate() {
        object_of[e] = k;
    }
    let mut dom = Vec::with_capacity(n);
    let mut cod = Vec::with_capacity(n);
    for f in 0..n {
        let ds: Vec<usize> = identities
            .iter()
            .copied()
            .filter(|&e| m[f][e] == f)
            .collect();
        let cs: Vec<usize> = identities
            .iter()
            .copied()
            .filter(|&e| m[e][f] == f)
            .collect();
        if ds.len() != 1 {
            return Err(NotACategory {
                reason: format!(
                    "arrow {f} has {} identities e with {f}∘e = {f} (expected exactly one, its domain)",
                    ds.len()
                ),
            });
        }
        if cs.len() != 1 {
            return Err(NotACategory {
                reason: format!(
                    "arrow {f} has {} identities e with e∘{f} = {f} (expected exactly one, its codomain)",
                    cs.len()
                ),
            });
        }
        dom.push(ObjId::new(object_of[ds[0]]).expect("fits"));
        cod.push(ObjId::new(object_of[cs[0]]).expect("fits"));
    }
    let ids = identities
        .iter()
        .map(|&e| ArrowId::new(e).expect("fits"))
        .collect();
    let mut c = FiniteCategory::with_budget(identities.len(), dom, cod, ids, DEFAULT_MAX_PAIRS)
        .map_err(|e| NotACategory {
            reason: e.to_string(),
        })?;
    for (g, row) in m.iter().enumerate() {
        for (f, &h) in row.iter().enumerate() {
            let (ga, fa) = (
                ArrowId::new(g).expect("fits"),
                ArrowId::new(f).expect("fits"),
            );
            let composable = c.composable(ga, fa);
            if h == undefined {
                continue; // a missing composite of a composable pair is reported by the checks
            }
            if !composable {
                return Err(NotACategory {
                    reason: format!(
                        "{g}∘{f} = {h} is defined, but {f} does not end where {g} starts"
                    ),
                });
            }
            c.set_composite(ga, fa, ArrowId::new(h).expect("fits"))
                .map_err(|e| NotACategory {
                    reason: e.to_string(),
                })?;
        }
    }
    Ok(c)
}

/// Writes a category as a table line (`m[i][j] = i∘j`, or `n`).
pub fn to_line(c: &FiniteCategory) -> String {
    let n = c.n_arrows();
    let mut s = String::from("[");
    for g in c.arrows() {
        if g.index() > 0 {
            s.push_str(", ");
        }
        s.push('[');
        for f in c.arrows() {
            if f.index() > 0 {
                s.push_str(", ");
            }
            let v = c.compose(g, f).map(|h| h.index()).unwrap_or(n);
            s.push_str(&v.to_string());
        }
        s.push(']');
    }
    s.push(']');
    s
}

/// One line of a table file: its 1-based number and text (blank lines and `#` comments skipped).
pub fn lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
}

/// The lines of a table file read one at a time from `r` (blank lines and `#` comments
/// skipped, like [`lines`]), so that memory follows the longest line, not the file. Each piece
/// is checked as it is read, as [`super::read_checked`] checks a whole file: a byte that can never
/// be in a table line (a control character other than tab and line ends) or that is not UTF-8
/// ends the reading at once with an error naming its byte offset, and so does passing `limit`
/// bytes in all ([`super::MAX_FILE_BYTES`] for a file).
pub struct LineReader<R> {
    r: R,
    file: String,
    limit: u64,
    offset: u64,
    line: usize,
    done: bool,
}

impl<R: std::io::BufRead> LineReader<R> {
    /// Lines of `r`; `file` names it in errors.
    pub fn new(r: R, file: &str, limit: u64) -> Self {
        LineReader {
            r,
            file: file.to_string(),
            limit,
            offset: 0,
            line: 0,
            done: false,
        }
    }

    /// The number of lines read so far (the line number of the last one).
    pub(crate) fn lines_read(&self) -> usize {
        self.line
    }

    fn fail(&mut self, message: String) -> Option<Result<(usize, String), TheoryError>> {
        self.done = true;
        Some(Err(TheoryError::of(ErrorKind::Io, &self.file, "", message)))
    }

    /// Reads one line (without its `\n`); `None` at the end of the input.
    fn read_line(&mut self) -> Result<Option<String>, String> {
        let mut buf: Vec<u8> = Vec::new();
        let start = self.offset;
        // Bytes of `buf` before `valid` are known to be UTF-8.
        let mut valid = 0;
        let mut any = false;
        loop {
            let avail = match self.r.fill_buf() {
                Ok(b) => b,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(format!("cannot read: {e}")),
            };
            if avail.is_empty() {
                self.done = true;
                break;
            }
            any = true;
            let (take, eol) = match avail.iter().position(|&b| b == b'\n') {
                Some(i) => (i + 1, true),
                None => (avail.len(), false),
            };
            let piece = &avail[..take];
            if self.offset + take as u64 > self.limit {
                return Err(format!("more than the limit of {} bytes", self.limit));
            }
            let control = piece.iter().position(|&b| super::is_control(b));
            let at = buf.len();
            buf.try_reserve(take)
                .map_err(|_| format!("cannot hold a line of more than {at} bytes"))?;
            buf.extend_from_slice(&piece[..take - usize::from(eol)]);
            self.r.consume(take);
            let base = self.offset;
            self.offset += take as u64;
            // The first bad byte of the piece: a control character, or one that is not UTF-8.
            let utf8 = match std::str::from_utf8(&buf[valid..]) {
                Ok(_) => {
                    valid = buf.len();
                    None
                }
                Err(e) if e.error_len().is_none() && !eol => {
                    valid += e.valid_up_to();
                    None
                }
                Err(e) => Some(valid + e.valid_up_to()),
            };
            match (control, utf8) {
                (Some(c), u) if u.is_none_or(|u| at + c < u) => {
                    return Err(super::control_byte(buf[at + c], base + c as u64))
                }
                (_, Some(u)) => {
                    return Err(format!(
                    "not UTF-8 text: byte 0x{:02x} at offset {} is not part of a valid character",
                    buf[u],
                    start + u as u64
                ))
                }
                _ => {}
            }
            if eol {
                break;
            }
        }
        if !any {
            return Ok(None);
        }
        if valid < buf.len() {
            return Err(format!(
                "not UTF-8 text: the input ends inside a character at offset {}",
                start + valid as u64
            ));
        }
        String::from_utf8(buf)
            .map(Some)
            .map_err(|e| format!("not UTF-8 text: {e}"))
    }
}

impl<R: std::io::BufRead> Iterator for LineReader<R> {
    type Item = Result<(usize, String), TheoryError>;
    fn next(&mut self) -> Option<Self::Item> {
        loop {
            if self.done {
                return None;
            }
            let line = match self.read_line() {
                Ok(Some(l)) => l,
                Ok(None) => return None,
                Err(m) => return self.fail(m),
            };
            self.line += 1;
            let t = line.trim();
            if !t.is_empty() && !t.starts_with('#') {
                return Some(Ok((self.line, t.to_string())));
            }
        }
    }
}

/// The numbered lines of a table file, each read or an error ([`file_lines`]).
pub type Lines = Box<dyn Iterator<Item = Result<(usize, String), TheoryError>>>;

/// The lines of the table file at `path`, read one at a time ([`LineReader`]) with the file
/// limit [`super::MAX_FILE_BYTES`]. `-` streams standard input the same way (it can then not
/// be read again), unless it was read whole already ([`super::read_text_within`]).
pub fn file_lines(path: &std::path::Path) -> Result<Lines, TheoryError> {
    Ok(Box::new(line_reader(path)?))
}

/// [`file_lines`], telling the read observer of `budget` that the file is read.
pub fn file_lines_within(
    path: &std::path::Path,
    budget: &crate::budget::Budget,
) -> Result<Lines, TheoryError> {
    Ok(Box::new(line_reader_with(path, &budget.read_limits())?))
}

/// A line iterator of the table file at `path` (see [`file_lines`]).
pub fn line_reader(
    path: &std::path::Path,
) -> Result<LineReader<Box<dyn std::io::BufRead>>, TheoryError> {
    line_reader_with(path, &super::ReadLimits::unlimited())
}

/// [`line_reader`] within `limits` (its read observer hears that the file is read).
pub(crate) fn line_reader_with(
    path: &std::path::Path,
    limits: &super::ReadLimits,
) -> Result<LineReader<Box<dyn std::io::BufRead>>, TheoryError> {
    if super::is_stdin(path) {
        let r: Box<dyn std::io::BufRead> = match super::take_stdin_stream() {
            Some(lock) => Box::new(lock),
            None => Box::new(super::stdin_text(limits)?.as_bytes()),
        };
        return Ok(LineReader::new(r, super::STDIN_NAME, super::MAX_FILE_BYTES));
    }
    let name = path.display().to_string();
    limits.report(super::ReadReport::File(&name));
    let io = |m: String| TheoryError::of(ErrorKind::Io, &name, "", m);
    let file = std::fs::File::open(path).map_err(|e| io(format!("cannot read: {e}")))?;
    let meta = file
        .metadata()
        .map_err(|e| io(format!("cannot read: {e}")))?;
    if meta.is_file() && meta.len() > super::MAX_FILE_BYTES {
        return Err(io(format!(
            "file of {} bytes, above the limit of {}",
            meta.len(),
            super::MAX_FILE_BYTES
        )));
    }
    Ok(LineReader::new(
        Box::new(std::io::BufReader::with_capacity(super::READ_CHUNK, file)),
        &name,
        super::MAX_FILE_BYTES,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::Arc;

    #[test]
    fn the_stop_flag_of_the_budget_stops_the_reading() {
        let line = "[[0, 1], [1, 0]]";
        let flag = Arc::new(AtomicBool::new(false));
        let b = crate::budget::Budget::unlimited().with_stop(flag.clone());
        let limits = b.read_limits();
        assert!(!limits.expired());
        assert_eq!(
            parse_matrix_with(line, "t", &limits).unwrap(),
            vec![vec![0, 1], vec![1, 0]]
        );
        flag.store(true, Ordering::Relaxed);
        assert!(limits.expired());
        let e = parse_matrix_with(line, "t", &limits).unwrap_err();
        assert_eq!(e.kind, crate::theory::ErrorKind::OutOfTime, "{e}");
        // A read without the flag on the same thread goes on as before.
        assert!(parse_matrix_with(line, "t", &crate::theory::ReadLimits::unlimited()).is_ok());
    }
}
