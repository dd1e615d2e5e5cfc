//! The streaming unit as pictures, drawn from its schedule: the architecture as a
//! Graphviz diagram ([`architecture_dot`]) and the cores' reservation table, which
//! operation of which region each core issues at each cycle of the front's interval
//! (`schedule_svg`, with the `cloud` feature).

use std::fmt::Write as _;

use super::{KIND_NAMES, Stream};

/// The architecture: buffers with their sizes, the two regions with their intervals and
/// latencies, the core pool, and where the words flow.
pub fn architecture_dot(s: &Stream) -> String {
    let sc = &s.schedule;
    let p = &s.params;
    let b = s.buffer_bits();
    let (f_ops, t_ops) = s.ops();
    let cores = sc.cores_per_kind();
    let list = |v: [u32; 8]| -> String {
        KIND_NAMES
            .iter()
            .zip(v)
            .filter(|&(_, n)| n > 0)
            .map(|(k, n)| format!("{n} {k}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut o = String::new();
    let _ = writeln!(
        o,
        "// The streaming unit for {} x {} frames (normal-rtl stream, docs/stream.md); \
         written by `cargo xtask regen`.",
        p.width, p.height
    );
    o.push_str("digraph stream {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\", fontsize=11];\n  edge [fontname=\"Helvetica\", fontsize=9];\n");
    let _ = writeln!(
        o,
        "  S_AXIS [shape=plaintext, label=\"S_TDATA 96\\nS_TVALID / S_TREADY\\nS_TUSER, S_TLAST\"];"
    );
    let _ = writeln!(
        o,
        "  LINE_BUF [label=\"line buffers\\n2 x {} + 3 pixels\\n{} bits\"];",
        p.width, b.line
    );
    let _ = writeln!(
        o,
        "  JOB_FIFO [label=\"job FIFO\\n{} neighbourhoods of 27 words\\n{} bits\"];",
        p.job_fifo, b.jobs
    );
    let _ = writeln!(
        o,
        "  FRONT [label=\"front: centroid to inverse and first trip\\none neighbourhood every {} cycles\\nlatency {} cycles\\n{} operations: {}\"];",
        sc.front.ii,
        sc.front.latency,
        f_ops.iter().sum::<u32>(),
        list(f_ops)
    );
    let _ = writeln!(
        o,
        "  QUEUE [label=\"iteration queue\\n{} neighbourhoods of {} words\\n{} bits\"];",
        p.queue,
        s.dataflow.live.len(),
        b.queue
    );
    if sc.trip.is_some() {
        let _ = writeln!(
            o,
            "  TRIPS [label=\"trip slots: one pass of the iteration\\n{} slots, one entering every {} cycles\\na slot's turn every {} cycles\\n{} operations: {}\"];",
            sc.slots,
            sc.trip.as_ref().map_or(0, |t| t.ii),
            sc.trip_period,
            t_ops.iter().sum::<u32>(),
            list(t_ops)
        );
    }
    let _ = writeln!(
        o,
        "  ROB [label=\"reorder buffer\\n{} results of 112 bits\\n{} bits\"];",
        p.rob, b.rob
    );
    let _ = writeln!(
        o,
        "  CORES [shape=box3d, label=\"pipelined cores, shared\\n{}\"];",
        list(cores)
    );
    let _ = writeln!(
        o,
        "  M_AXIS [shape=plaintext, label=\"M_TDATA 128\\nM_TVALID / M_TREADY\\nM_TUSER, M_TLAST\"];"
    );
    o.push_str("  S_AXIS -> LINE_BUF [label=\"a pixel\"];\n");
    o.push_str("  LINE_BUF -> JOB_FIFO [label=\"3 x 3 window, finite\"];\n");
    o.push_str("  LINE_BUF -> ROB [label=\"border, non-finite\", style=dashed];\n");
    o.push_str("  JOB_FIFO -> FRONT;\n");
    o.push_str("  FRONT -> ROB [label=\"done\"];\n");
    if sc.trip.is_some() {
        o.push_str("  FRONT -> QUEUE [label=\"iterates\"];\n");
        o.push_str("  QUEUE -> TRIPS [label=\"a free slot\"];\n");
        o.push_str("  TRIPS -> TRIPS [label=\"not yet\"];\n");
        o.push_str("  TRIPS -> ROB [label=\"stop rule or N_MAX\"];\n");
        o.push_str("  TRIPS -> CORES [dir=both, style=dotted];\n");
    }
    o.push_str("  FRONT -> CORES [dir=both, style=dotted];\n");
    o.push_str("  ROB -> M_AXIS [label=\"raster order\"];\n");
    o.push_str("  { rank=same; FRONT; CORES; }\n}\n");
    o
}

/// The reservation table: one row per core, one column per cycle of the front's
/// interval, each cell the region whose operation the core issues then (the trips'
/// repeat every `trip_ii` cycles).
#[cfg(feature = "cloud")]
pub fn schedule_svg(s: &Stream, title: &str) -> Result<String, String> {
    use plotters::prelude::*;
    let sc = &s.schedule;
    let ii = sc.front.ii as usize;
    let n = sc.cores.len();
    let mut cell = vec![vec![0u8; ii]; n];
    if let Some(t) = &sc.trip {
        for o in &t.ops {
            for j in (o.at % t.ii..sc.front.ii).step_by(t.ii as usize) {
                cell[o.core as usize][j as usize] = 2;
            }
        }
    }
    for o in &sc.front.ops {
        cell[o.core as usize][(o.at % sc.front.ii) as usize] = 1;
    }
    let names = super::schedule::core_names(&sc.cores);
    let (cw, ch, left, top) = (26i32, 13i32, 70i32, 60i32);
    let size = (
        (left + cw * ii as i32 + 230) as u32,
        (top + ch * n as i32 + 40) as u32,
    );
    let font = crate::picture::font_family();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        let e = |e: DrawingAreaErrorKind<_>| e.to_string();
        root.fill(&WHITE).map_err(e)?;
        let text = TextStyle::from((font, 12).into_font()).color(&BLACK);
        let small = TextStyle::from((font, 10).into_font()).color(&BLACK);
        root.draw_text(title, &TextStyle::from((font, 15).into_font()), (8, 8))
            .map_err(e)?;
        let front = RGBColor(230, 140, 40);
        let trip = RGBColor(60, 110, 200);
        for c in 0..ii {
            root.draw_text(&c.to_string(), &small, (left + cw * c as i32 + 8, top - 14))
                .map_err(e)?;
        }
        for (r, row) in cell.iter().enumerate() {
            let y = top + ch * r as i32;
            root.draw_text(&names[r], &small, (8, y + 1)).map_err(e)?;
            for (c, &v) in row.iter().enumerate() {
                let x = left + cw * c as i32;
                let fill = match v {
                    1 => front.filled(),
                    2 => trip.filled(),
                    _ => RGBColor(245, 245, 245).filled(),
                };
                root.draw(&Rectangle::new([(x, y), (x + cw - 2, y + ch - 2)], fill))
                    .map_err(e)?;
            }
        }
        let lx = left + cw * ii as i32 + 20;
        let legend = [
            (
                front,
                format!("front: a neighbourhood every {} cycles", sc.front.ii),
            ),
            (
                trip,
                format!(
                    "trips: one every {} cycles",
                    sc.trip.as_ref().map_or(0, |t| t.ii)
                ),
            ),
            (RGBColor(245, 245, 245), "free".to_string()),
        ];
        for (i, (col, label)) in legend.iter().enumerate() {
            let y = top + 20 * i as i32;
            root.draw(&Rectangle::new([(lx, y), (lx + 12, y + 12)], col.filled()))
                .map_err(e)?;
            root.draw_text(label, &small, (lx + 18, y)).map_err(e)?;
        }
        root.draw_text("cycle of the front's interval", &text, (left, top - 32))
            .map_err(e)?;
        root.present().map_err(e)?;
    }
    Ok(svg)
}
