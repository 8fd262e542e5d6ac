//! Nearest-neighbour lists of the cities, which bound every neighbourhood of the search.

use super::instance::MtspInstance;

/// For every city, the other cities ordered by distance (ties by index), cut at a length.
#[derive(Debug, Clone)]
pub(crate) struct Neighbours {
    width: usize,
    /// Row c (c = 1..n; row 0 is empty) holds city c's nearest cities.
    list: Vec<usize>,
}

impl Neighbours {
    /// The `width` nearest cities of every city (fewer when there are fewer cities).
    pub fn new(inst: &MtspInstance, width: usize) -> Self {
        let n = inst.num_nodes();
        let width = width.min(n.saturating_sub(2));
        let mut list = vec![0; n * width];
        let mut row: Vec<(f64, usize)> = Vec::with_capacity(n);
        for c in 1..n {
            row.clear();
            row.extend((1..n).filter(|&o| o != c).map(|o| (inst.dist(c, o), o)));
            let cmp = |a: &(f64, usize), b: &(f64, usize)| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1));
            if width < row.len() {
                row.select_nth_unstable_by(width, cmp);
                row.truncate(width);
            }
            row.sort_unstable_by(cmp);
            for (slot, &(_, o)) in list[c * width..(c + 1) * width].iter_mut().zip(&row) {
                *slot = o;
            }
        }
        Neighbours { width, list }
    }

    /// City `c`'s nearest cities, nearest first.
    #[inline]
    pub fn of(&self, c: usize) -> &[usize] {
        &self.list[c * self.width..(c + 1) * self.width]
    }
}
