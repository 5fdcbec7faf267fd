//! Connected components of a cell mask (8-connectivity, the moves a robot on the grid can make).

/// Labels of the 8-connected components of `mask`: 0 for cells outside the mask, 1..=n for
/// the components, numbered in row-major order of their first cell. Returns the labels and the
/// size of each component (index 0 unused).
///
/// ```
/// use mllm_search_map::components::label_components;
/// let mask = [true, false, true,
///             true, false, false,
///             false, false, true];
/// let (labels, sizes) = label_components(&mask, 3, 3);
/// assert_eq!(labels, vec![1, 0, 2, 1, 0, 0, 0, 0, 3]);
/// assert_eq!(sizes, vec![0, 2, 1, 1]);
/// ```
pub fn label_components(mask: &[bool], width: usize, height: usize) -> (Vec<u32>, Vec<usize>) {
    assert_eq!(
        mask.len(),
        width * height,
        "mask size does not match width x height"
    );
    let mut labels = vec![0u32; mask.len()];
    let mut sizes = vec![0usize];
    let mut stack: Vec<usize> = Vec::new();
    for start in 0..mask.len() {
        if !mask[start] || labels[start] != 0 {
            continue;
        }
        let label = sizes.len() as u32;
        let mut size = 0usize;
        labels[start] = label;
        stack.push(start);
        while let Some(i) = stack.pop() {
            size += 1;
            let (x, y) = (i % width, i / width);
            let (x0, x1) = (x.saturating_sub(1), (x + 1).min(width - 1));
            let (y0, y1) = (y.saturating_sub(1), (y + 1).min(height - 1));
            for ny in y0..=y1 {
                for nx in x0..=x1 {
                    let j = ny * width + nx;
                    if mask[j] && labels[j] == 0 {
                        labels[j] = label;
                        stack.push(j);
                    }
                }
            }
        }
        sizes.push(size);
    }
    (labels, sizes)
}
