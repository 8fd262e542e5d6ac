//! Placing point labels: each label takes the first of eight spots around its point that
//! overlaps the fewest markers and labels already placed.

use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A pixel rectangle: (left, top, right, bottom).
pub(crate) type Box2 = (i32, i32, i32, i32);

/// A label to place next to a point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LabelItem {
    /// The point, in pixels.
    pub at: (i32, i32),
    /// The label's width and height, in pixels.
    pub size: (i32, i32),
    /// Distance kept between the point and the label.
    pub gap: i32,
    /// Try the spot above-left first (else below-right first).
    pub upper_left_first: bool,
}

/// Where a label goes: its offset from the point and the text anchor to use there.
#[derive(Clone, Copy)]
pub(crate) struct Placed {
    /// Offset of the anchor from the point, in pixels.
    pub offset: (i32, i32),
    /// The text anchor at that offset.
    pub pos: Pos,
}

fn overlap(a: Box2, b: Box2) -> i64 {
    let w = (a.2.min(b.2) - a.0.max(b.0)).max(0);
    let h = (a.3.min(b.3) - a.1.max(b.1)).max(0);
    i64::from(w) * i64::from(h)
}

/// Chooses a spot for every label, in order, avoiding `obstacles` (markers), the labels
/// placed before it, and the outside of `bounds`.
pub(crate) fn place_labels(items: &[LabelItem], obstacles: &[Box2], bounds: Box2) -> Vec<Placed> {
    let mut taken: Vec<Box2> = obstacles.to_vec();
    let mut out = Vec::with_capacity(items.len());
    for item in items {
        let (w, h) = item.size;
        let g = item.gap;
        // (dx, dy, horizontal anchor, vertical anchor), the below-right spot first.
        let mut spots = [
            (g, g, HPos::Left, VPos::Top),
            (-g, -g, HPos::Right, VPos::Bottom),
            (g, -g, HPos::Left, VPos::Bottom),
            (-g, g, HPos::Right, VPos::Top),
            (g + 2, 0, HPos::Left, VPos::Center),
            (-g - 2, 0, HPos::Right, VPos::Center),
            (0, -g - 2, HPos::Center, VPos::Bottom),
            (0, g + 2, HPos::Center, VPos::Top),
        ];
        if item.upper_left_first {
            spots.swap(0, 1);
        }
        let boxed = |&(dx, dy, hp, vp): &(i32, i32, HPos, VPos)| {
            let x = item.at.0 + dx;
            let y = item.at.1 + dy;
            let left = match hp {
                HPos::Left => x,
                HPos::Center => x - w / 2,
                HPos::Right => x - w,
            };
            let top = match vp {
                VPos::Top => y,
                VPos::Center => y - h / 2,
                VPos::Bottom => y - h,
            };
            (left, top, left + w, top + h)
        };
        let cost = |b: Box2| {
            let outside = i64::from(w) * i64::from(h) - overlap(b, bounds);
            taken.iter().map(|&t| overlap(b, t)).sum::<i64>() + 4 * outside
        };
        let best = spots
            .iter()
            .min_by_key(|s| cost(boxed(s)))
            .copied()
            .unwrap_or(spots[0]);
        taken.push(boxed(&best));
        out.push(Placed {
            offset: (best.0, best.1),
            pos: Pos::new(best.2, best.3),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_avoid_each_other() {
        let item = |at| LabelItem {
            at,
            size: (20, 10),
            gap: 3,
            upper_left_first: false,
        };
        // Two points close together: the second label must not take the first one's spot.
        let placed = place_labels(&[item((50, 50)), item((52, 52))], &[], (0, 0, 200, 200));
        assert_eq!(placed[0].offset, (3, 3));
        assert_ne!(placed[1].offset, (3, 3));
    }

    #[test]
    fn labels_stay_inside() {
        let item = LabelItem {
            at: (198, 198),
            size: (20, 10),
            gap: 3,
            upper_left_first: false,
        };
        let placed = place_labels(&[item], &[], (0, 0, 200, 200));
        assert_eq!(placed[0].offset, (-3, -3));
    }
}
