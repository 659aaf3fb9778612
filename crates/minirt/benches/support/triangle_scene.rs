//! The benchmarks' big scene of `tr` lines, one generator for the parse
//! bench (`benches/parse.rs`) and the million-triangle reader
//! (`examples/parse_million.rs`): `count` small triangles on a 1000-wide
//! grid, each of its own color (so no two consecutive lines merge into a
//! run), written with six decimals as exporters write them.

use std::io::Write;

/// Writes the scene: an `A`, `C` and `L` line, then `count` `tr` lines.
pub fn write_triangle_scene(count: u32, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(out, "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nL 0,10,0 0.5")?;
    for i in 0..count {
        let x = f64::from(i % 1000) * 0.013 - 6.5;
        let y = f64::from(i / 1000) * 0.013 - 6.5;
        writeln!(
            out,
            "tr {x:.6},{y:.6},20.123456 {:.6},{y:.6},20.654321 {x:.6},{:.6},21.000001 {},{},{}",
            x + 0.0125,
            y + 0.0125,
            i % 256,
            (i / 256) % 256,
            255 - i % 256
        )?;
    }
    Ok(())
}
