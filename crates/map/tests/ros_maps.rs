//! ROS map_server maps: save and load round trips, P2/P5/PNG images, and clear errors.

use std::path::PathBuf;

use mllm_search_map::grid::{FREE, OCCUPIED, OccupancyGrid, Origin, UNKNOWN};
use mllm_search_map::ros::{load_map, save_map};
use proptest::prelude::*;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mllm-search-ros-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    #[test]
    fn save_then_load_is_identity(
        w in 1usize..40,
        h in 1usize..40,
        cells in proptest::collection::vec(prop_oneof![Just(FREE), Just(OCCUPIED), Just(UNKNOWN)], 1600),
        res in 0.01f64..0.5,
        ox in -50.0f64..50.0,
        oy in -50.0f64..50.0,
        case in 0u32..1_000_000,
    ) {
        let mut grid = OccupancyGrid::new(w, h, res, Origin { x: ox, y: oy, yaw: 0.0 });
        grid.data.copy_from_slice(&cells[..w * h]);
        let dir = tmp(&format!("rt{case}"));
        let yaml = dir.join("m.yaml");
        save_map(&grid, &yaml).unwrap();
        let back = load_map(&yaml).unwrap();
        prop_assert_eq!(back.geometry.width, w);
        prop_assert_eq!(back.geometry.height, h);
        prop_assert!((back.geometry.resolution - res).abs() < 1e-12);
        prop_assert!((back.geometry.origin.x - ox).abs() < 1e-12 && (back.geometry.origin.y - oy).abs() < 1e-12);
        prop_assert_eq!(&back.data, &grid.data);
        std::fs::remove_dir_all(dir).ok();
    }
}

#[test]
fn lower_left_pixel_is_the_origin() {
    // Image row 0 is the top: the bottom-left pixel must be cell (0, 0) at the origin.
    let dir = tmp("origin");
    // 2 x 2: top row black/white, bottom row white/black.
    std::fs::write(dir.join("m.pgm"), b"P2\n2 2\n255\n0 255\n255 0\n").unwrap();
    std::fs::write(dir.join("m.yaml"), "image: m.pgm\nresolution: 1.0\norigin: [10.0, 20.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n").unwrap();
    let g = load_map(&dir.join("m.yaml")).unwrap();
    assert_eq!(g.value(0, 0), FREE, "bottom-left");
    assert_eq!(g.value(1, 0), OCCUPIED, "bottom-right");
    assert_eq!(g.value(0, 1), OCCUPIED, "top-left");
    assert_eq!(g.geometry.world_to_cell(10.5, 20.5), Some((0, 0)));
    assert_eq!(g.geometry.world_to_cell(11.5, 21.5), Some((1, 1)));
}

#[test]
fn png_and_p5_read_the_same() {
    let dir = tmp("png");
    let pixels: Vec<u8> = (0..64).map(|i| [0u8, 254, 205, 128][i % 4]).collect();
    image::GrayImage::from_raw(8, 8, pixels.clone())
        .unwrap()
        .save(dir.join("m.png"))
        .unwrap();
    let mut pgm = b"P5\n8 8\n255\n".to_vec();
    pgm.extend(&pixels);
    std::fs::write(dir.join("m.pgm"), pgm).unwrap();
    let head = "resolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    std::fs::write(dir.join("png.yaml"), format!("image: m.png\n{head}")).unwrap();
    std::fs::write(dir.join("pgm.yaml"), format!("image: m.pgm\n{head}")).unwrap();
    let a = load_map(&dir.join("png.yaml")).unwrap();
    let b = load_map(&dir.join("pgm.yaml")).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.counts(), (16, 16, 32));
}

#[test]
fn errors_name_the_file_and_problem() {
    let dir = tmp("errors");
    let missing = load_map(&dir.join("nope.yaml")).unwrap_err().to_string();
    assert!(missing.contains("nope.yaml"), "{missing}");
    std::fs::write(
        dir.join("bad.yaml"),
        "image: m.pgm\nresolution: [0.05\norigin: [0, 0, 0]\n",
    )
    .unwrap();
    let bad = load_map(&dir.join("bad.yaml")).unwrap_err().to_string();
    assert!(bad.contains("bad.yaml") && bad.contains("line"), "{bad}");
    std::fs::write(dir.join("gif.gif"), b"GIF89a\x01\x00\x01\x00\x00\x00\x00;").unwrap();
    std::fs::write(
        dir.join("gif.yaml"),
        "image: gif.gif\nresolution: 0.05\norigin: [0, 0, 0]\n",
    )
    .unwrap();
    let gif = load_map(&dir.join("gif.yaml")).unwrap_err().to_string();
    assert!(
        gif.contains("not supported") && gif.contains("PGM"),
        "{gif}"
    );
    std::fs::write(dir.join("junk.pgm"), b"hello").unwrap();
    std::fs::write(
        dir.join("junk.yaml"),
        "image: junk.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
    )
    .unwrap();
    let junk = load_map(&dir.join("junk.yaml")).unwrap_err().to_string();
    assert!(junk.contains("junk.pgm"), "{junk}");
    std::fs::write(
        dir.join("noimg.yaml"),
        "image: absent.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
    )
    .unwrap();
    let noimg = load_map(&dir.join("noimg.yaml")).unwrap_err().to_string();
    assert!(noimg.contains("absent.pgm"), "{noimg}");
}
