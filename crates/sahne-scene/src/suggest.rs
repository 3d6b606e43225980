//! "Did you mean" for names a file defines (materials): an index of the names built once per
//! check, so that each unknown name is compared with a bounded number of candidates, not with
//! every name, which is quadratic in the size of the file (docs/benchmarks.md, "Figures behind
//! the code's shape").

use std::collections::BTreeMap;

/// At most this many candidates are compared with one unknown name.
pub(crate) const MAX_CANDIDATES: usize = 64;

/// Candidates taken on each side of the word's place in each sorted list of one length.
const NEIGHBOURS: usize = 8;

/// The names of one length, in name order and in the order of their reversed spelling.
struct SameLength<'a> {
    forward: Vec<&'a str>,
    backward: Vec<(String, &'a str)>,
}

/// The names by length.
pub(crate) struct NameIndex<'a> {
    by_len: BTreeMap<usize, SameLength<'a>>,
}

/// Whether `d` is near enough for candidate `c` to be a typo's target: an edit distance of at
/// most 2, or a third of the candidate's length.
fn near_enough(d: usize, c: &str) -> bool {
    d <= 2.max(c.chars().count() / 3)
}

fn reversed(s: &str) -> String {
    s.chars().rev().collect()
}

/// Up to `n` entries of `list` on each side of position `at`.
fn around<T>(list: &[T], at: usize, n: usize) -> impl Iterator<Item = &T> {
    list[at.saturating_sub(n)..(at + n).min(list.len())].iter()
}

impl<'a> NameIndex<'a> {
    /// The index of `names` (built in n log n).
    pub(crate) fn new(names: impl IntoIterator<Item = &'a str>) -> Self {
        let mut by_len: BTreeMap<usize, SameLength<'a>> = BTreeMap::new();
        for n in names {
            let e = by_len
                .entry(n.chars().count())
                .or_insert_with(|| SameLength { forward: Vec::new(), backward: Vec::new() });
            e.forward.push(n);
            e.backward.push((reversed(n), n));
        }
        for e in by_len.values_mut() {
            e.forward.sort_unstable();
            e.backward.sort_unstable();
        }
        NameIndex { by_len }
    }

    /// The name nearest to `word` by edit distance when one is near enough to be a typo, and
    /// the number of names compared (at most [`MAX_CANDIDATES`]).
    ///
    /// A name can only be near enough if its length differs from the word's by no more than
    /// the distance allowed (edit distance is at least the difference of lengths), so only
    /// those lengths are looked at, the closest first. Of each length, the candidates are the
    /// names beside the word's place in name order (they share its longest beginnings) and in
    /// the order of reversed spellings (its longest endings): a typo keeps one or the other.
    /// A heuristic, so a suggestion may be missed among many similar names, never a wrong one
    /// made; deterministic.
    pub(crate) fn nearest(&self, word: &str) -> (Option<&'a str>, usize) {
        let len = word.chars().count();
        // a name of length l is allowed a distance of max(2, l / 3), at least |l - len|: so
        // l <= 3 (len + 2) / 2 bounds the lengths looked at
        let hi = 3 * (len + 2) / 2;
        let mut lengths: Vec<usize> = self
            .by_len
            .range(..=hi)
            .map(|(&l, _)| l)
            .filter(|&l| l.abs_diff(len) <= 2.max(l / 3))
            .collect();
        lengths.sort_by_key(|&l| (l.abs_diff(len), l));
        let back = reversed(word);
        let mut best: Option<(usize, &'a str)> = None;
        let mut compared = 0;
        'lengths: for l in lengths {
            let e = &self.by_len[&l];
            let at = e.forward.partition_point(|c| *c < word);
            let at_back = e.backward.partition_point(|(r, _)| r.as_str() < back.as_str());
            let beside = around(&e.forward, at, NEIGHBOURS).copied();
            let beside_back = around(&e.backward, at_back, NEIGHBOURS).map(|(_, c)| *c);
            for c in beside.chain(beside_back) {
                if compared == MAX_CANDIDATES {
                    break 'lengths;
                }
                compared += 1;
                let d = strsim::levenshtein(word, c);
                if near_enough(d, c) && best.is_none_or(|(bd, bc)| (d, c) < (bd, bc)) {
                    best = Some((d, c));
                }
            }
        }
        (best.map(|(_, c)| c), compared)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_typo_finds_its_name_among_many() {
        let names: Vec<String> = (0..3000).map(|i| format!("material_{i:04}")).collect();
        let index = NameIndex::new(names.iter().map(String::as_str));
        assert_eq!(index.nearest("material_1234x").0, Some("material_1234"));
        assert_eq!(index.nearest("naterial_0007").0, Some("material_0007"));
        assert_eq!(NameIndex::new(["red", "green"]).nearest("gren").0, Some("green"));
        assert_eq!(NameIndex::new(["red", "green"]).nearest("blue").0, None);
    }

    #[test]
    fn three_thousand_unknown_names_against_three_thousand_cost_a_bounded_number_of_comparisons() {
        let names: Vec<String> = (0..3000).map(|i| format!("mat{i:05}")).collect();
        let index = NameIndex::new(names.iter().map(String::as_str));
        let total: usize = (0..3000).map(|i| index.nearest(&format!("tam{i:05}q")).1).sum();
        // every name against every unknown would be 9,000,000
        assert!(total <= 3000 * MAX_CANDIDATES, "{total} comparisons");
        assert!(total > 0);
    }
}
