//! Which entries of a vertex attribute (normals, (u, v)) the corners of each
//! triangle use. Many models index their normals and (u, v) with the
//! positions' own numbers (`f 3/3/3 4/4/4 5/5/5`); such a mesh keeps no
//! second list of index triples (120 MB for 10 million triangles).

use super::NO_INDEX;

/// The attribute indices of a mesh's triangles.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub enum CornerIndices {
    /// No triangle has the attribute.
    #[default]
    Absent,
    /// Every corner uses the entry its position index names.
    SameAsPositions,
    /// Each triangle's own three indices ([`NO_INDEX`] for a face without the attribute).
    PerTriangle(Vec<[u32; 3]>),
}

impl CornerIndices {
    /// The indices of a list of triples beside the triangles' position
    /// `triangles` (an empty list: no triangle has the attribute).
    pub fn of(list: Vec<[u32; 3]>, triangles: &[[u32; 3]]) -> CornerIndices {
        CornerIndices::without_list(&list, triangles).unwrap_or(CornerIndices::PerTriangle(list))
    }

    /// [`CornerIndices::of`] a list that stays where it is (copied when kept).
    pub fn copied(list: &[[u32; 3]], triangles: &[[u32; 3]]) -> CornerIndices {
        CornerIndices::without_list(list, triangles).unwrap_or_else(|| CornerIndices::PerTriangle(list.to_vec()))
    }

    /// The indices of `list` when they need no list of their own.
    fn without_list(list: &[[u32; 3]], triangles: &[[u32; 3]]) -> Option<CornerIndices> {
        if list.is_empty() {
            Some(CornerIndices::Absent)
        } else if list == triangles {
            Some(CornerIndices::SameAsPositions)
        } else {
            None
        }
    }

    /// Triangle `k`'s attribute indices, given its position indices
    /// `positions`; `None` when its face has no such attribute.
    #[inline]
    pub fn of_triangle(&self, k: usize, positions: [u32; 3]) -> Option<[u32; 3]> {
        let indices = match self {
            CornerIndices::Absent => return None,
            CornerIndices::SameAsPositions => positions,
            CornerIndices::PerTriangle(list) => *list.get(k)?,
        };
        (indices[0] != NO_INDEX).then_some(indices)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_list_equal_to_the_positions_is_not_kept() {
        let triangles = [[0, 1, 2], [2, 1, 3]];
        assert_eq!(CornerIndices::of(Vec::new(), &triangles), CornerIndices::Absent);
        let same = CornerIndices::of(triangles.to_vec(), &triangles);
        assert_eq!(same, CornerIndices::SameAsPositions);
        assert_eq!(same.of_triangle(1, triangles[1]), Some([2, 1, 3]));
        let own = CornerIndices::of(vec![[5, 6, 7], [NO_INDEX; 3]], &triangles);
        assert_eq!(own.of_triangle(0, triangles[0]), Some([5, 6, 7]));
        assert_eq!(own.of_triangle(1, triangles[1]), None);
        assert_eq!(CornerIndices::Absent.of_triangle(0, triangles[0]), None);
        assert_eq!(
            CornerIndices::copied(&triangles, &triangles),
            CornerIndices::SameAsPositions
        );
        assert_eq!(
            CornerIndices::copied(&[[5, 6, 7]], &triangles[..1]),
            CornerIndices::PerTriangle(vec![[5, 6, 7]])
        );
    }
}
