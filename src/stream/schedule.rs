//! The streaming unit's schedule: every IP operation of the derived dataflow placed on a
//! core and a cycle, as data (a modulo reservation table per region) that both models
//! and an emitter read.
//!
//! The front accepts a neighbourhood every `front_ii` cycles, the iteration engine a trip
//! every `trip_ii` cycles (which divides `front_ii`); operation `o` of a neighbourhood
//! that entered at cycle `t` issues at `t + at(o)` on core `core(o)`. A core serves
//! both regions: the trips hold the residues modulo `trip_ii` they were placed on, the
//! front takes the others, so no two operations ever meet on one core. Placement is list
//! scheduling in dataflow order (every operation as early as its operands and a free
//! residue allow); a region without recurrences always places.

use super::derive::{Dataflow, Node, NodeId, Region};
use crate::arith::OpKind;
use crate::unit::Latencies;

/// One placed operation: the node, its core (an index into [`Schedule::cores`]) and
/// its issue cycle from the region's entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Placed {
    /// The operation's node.
    pub node: NodeId,
    /// Its core.
    pub core: u16,
    /// Its issue cycle from the region's entry.
    pub at: u32,
}

/// One region's schedule.
#[derive(Clone, Debug)]
pub struct RegionSchedule {
    /// Cycles between two entries.
    pub ii: u32,
    /// Every IP operation, in dataflow order.
    pub ops: Vec<Placed>,
    /// The cycle (from the entry) at which each node's word is there to read.
    pub ready: Vec<u32>,
    /// Cycles from the entry until every result is there.
    pub latency: u32,
    /// The operations issuing at each residue modulo `ii`: (index into `ops`).
    pub by_residue: Vec<Vec<u32>>,
    /// Pipeline register bits: each word held from the cycle it is there to its last
    /// reader, one copy per entry in flight over that span.
    pub reg_bits: u64,
}

/// The whole schedule.
#[derive(Clone, Debug)]
pub struct Schedule {
    /// The cores, by kind in `OpKind::ALL` order: ADD1, ADD2, ..., LE1.
    pub cores: Vec<OpKind>,
    /// The latency of each kind (indexed like `OpKind::ALL`).
    pub latency: [u32; 8],
    /// The front's schedule.
    pub front: RegionSchedule,
    /// A trip's schedule.
    pub trip: Option<RegionSchedule>,
    /// Cycles from a trip's entry to its slot's next entry: the trip's latency rounded up
    /// to a multiple of `trip_ii`.
    pub trip_period: u32,
    /// Neighbourhoods the iteration engine holds at once: `trip_period / trip_ii`.
    pub slots: u32,
}

/// Why a schedule cannot be made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScheduleError(pub String);

impl std::fmt::Display for ScheduleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for ScheduleError {}

/// The fewest cores of each kind that the initiation intervals allow.
pub fn fewest_cores(df: &Dataflow, front_ii: u32, trip_ii: u32) -> [u32; 8] {
    let f = df.front.ops();
    let t = df.trip.as_ref().map_or([0; 8], Region::ops);
    std::array::from_fn(|k| {
        // Per front period: the front's operations and front_ii / trip_ii trips'.
        let per = f[k] + t[k] * (front_ii / trip_ii);
        per.div_ceil(front_ii).max(t[k].div_ceil(trip_ii))
    })
}

/// The cores' names: the kind's name in capitals and a number from 1 (`ADD1`, `LE1`).
pub fn core_names(cores: &[OpKind]) -> Vec<String> {
    let mut seen = [0u32; 8];
    cores
        .iter()
        .map(|&k| {
            let i = crate::ip::kind_index(k);
            seen[i] += 1;
            format!("{}{}", super::KIND_NAMES[i].to_uppercase(), seen[i])
        })
        .collect()
}

fn place(
    region: &Region,
    ii: u32,
    cores: &[OpKind],
    latency: &[u32; 8],
    busy: &mut [Vec<bool>],
) -> RegionSchedule {
    let g = &region.graph;
    let need = region.needed();
    let mut ready = vec![0u32; g.nodes.len()];
    let mut ops = Vec::new();
    for (i, &n) in g.nodes.iter().enumerate() {
        if !need[i] {
            continue;
        }
        let earliest = n.inputs().map(|j| ready[j as usize]).max().unwrap_or(0);
        ready[i] = match n {
            Node::Core(kind, ..) => {
                let mut t = earliest;
                let core = loop {
                    let r = (t % ii) as usize;
                    if let Some(c) = (0..cores.len()).find(|&c| cores[c] == kind && !busy[c][r]) {
                        busy[c][r] = true;
                        break c;
                    }
                    t += 1;
                };
                ops.push(Placed {
                    node: i as NodeId,
                    core: core as u16,
                    at: t,
                });
                t + latency[crate::ip::kind_index(kind)]
            }
            _ => earliest,
        };
    }
    let outputs = region
        .readout
        .iter()
        .chain(&region.state)
        .chain([&region.done]);
    let latency_cycles = outputs
        .map(|&o| ready[o as usize])
        .max()
        .unwrap_or(0)
        .max(1);
    let mut by_residue = vec![Vec::new(); ii as usize];
    for (k, p) in ops.iter().enumerate() {
        by_residue[(p.at % ii) as usize].push(k as u32);
    }
    let mut rs = RegionSchedule {
        ii,
        ops,
        ready,
        latency: latency_cycles,
        by_residue,
        reg_bits: 0,
    };
    rs.reg_bits = reg_bits(region, &rs, latency_cycles);
    rs
}

/// The pipeline register bits of a placed region whose results are held until `end`
/// cycles after its entry.
fn reg_bits(region: &Region, rs: &RegionSchedule, end: u32) -> u64 {
    let g = &region.graph;
    let need = region.needed();
    let (ready, ops, ii) = (&rs.ready, &rs.ops, rs.ii);
    // Lifetimes: from the cycle a word is there to its last reader (an operation's issue,
    // or the region's end for a result).
    let mut last = vec![0u32; g.nodes.len()];
    let issue: std::collections::HashMap<NodeId, u32> =
        ops.iter().map(|p| (p.node, p.at)).collect();
    for (i, &n) in g.nodes.iter().enumerate() {
        if !need[i] {
            continue;
        }
        let when = issue.get(&(i as NodeId)).copied().unwrap_or(ready[i]);
        for j in n.inputs() {
            last[j as usize] = last[j as usize].max(when);
        }
    }
    let end = end.max(rs.latency);
    for &o in region
        .readout
        .iter()
        .chain(&region.state)
        .chain([&region.done])
    {
        last[o as usize] = end;
    }
    let width = |n: Node| if n.is_bool() { 1 } else { 32 };
    g.nodes
        .iter()
        .enumerate()
        .filter(|&(i, n)| need[i] && !matches!(n, Node::Const(_)))
        .map(|(i, &n)| {
            let life = last[i].saturating_sub(ready[i]);
            u64::from(life.div_ceil(ii)) * width(n)
        })
        .sum()
}

/// Schedules a dataflow on `cores` (per kind, indexed like `OpKind::ALL`).
pub fn schedule(
    df: &Dataflow,
    front_ii: u32,
    trip_ii: u32,
    cores_per_kind: [u32; 8],
    latencies: &Latencies,
) -> Result<Schedule, ScheduleError> {
    if front_ii == 0 || trip_ii == 0 || !front_ii.is_multiple_of(trip_ii) {
        return Err(ScheduleError(format!(
            "--trip-ii {trip_ii} must be at least 1 and divide --front-ii {front_ii}"
        )));
    }
    let latency = OpKind::ALL.map(|k| latencies.of(k));
    let cores: Vec<OpKind> = OpKind::ALL
        .iter()
        .zip(cores_per_kind)
        .flat_map(|(&k, n)| std::iter::repeat_n(k, n as usize))
        .collect();
    let f_ops = df.front.ops();
    let t_ops = df.trip.as_ref().map_or([0; 8], Region::ops);
    for i in 0..OpKind::ALL.len() {
        let have = cores_per_kind[i] * front_ii;
        let want = f_ops[i] + t_ops[i] * (front_ii / trip_ii);
        if want > have || t_ops[i] > cores_per_kind[i] * trip_ii {
            return Err(ScheduleError(format!(
                "{} {} core(s) cannot take {} operations per {} cycles ({} per neighbourhood \
                 in the front every {front_ii} cycles, {} per trip every {trip_ii}); at these \
                 intervals it needs {}",
                cores_per_kind[i],
                super::KIND_NAMES[i],
                want,
                front_ii,
                f_ops[i],
                t_ops[i],
                fewest_cores(df, front_ii, trip_ii)[i],
            )));
        }
    }
    let mut busy_t = vec![vec![false; trip_ii as usize]; cores.len()];
    let mut trip = df
        .trip
        .as_ref()
        .map(|t| (t, place(t, trip_ii, &cores, &latency, &mut busy_t)));
    let (trip_period, slots) = match &mut trip {
        Some((region, t)) => {
            let p = t.latency.div_ceil(trip_ii) * trip_ii;
            // The trips' words wait for their slot's next turn: count them to the period.
            t.reg_bits = reg_bits(region, t, p);
            (p, p / trip_ii)
        }
        None => (0, 0),
    };
    let trip = trip.map(|(_, t)| t);
    let mut busy_f: Vec<Vec<bool>> = busy_t
        .iter()
        .map(|b| {
            (0..front_ii as usize)
                .map(|r| b[r % trip_ii as usize])
                .collect()
        })
        .collect();
    let front = place(&df.front, front_ii, &cores, &latency, &mut busy_f);
    Ok(Schedule {
        cores,
        latency,
        front,
        trip,
        trip_period,
        slots,
    })
}

impl Schedule {
    /// Cores per kind (indexed like `OpKind::ALL`).
    pub fn cores_per_kind(&self) -> [u32; 8] {
        let mut n = [0; 8];
        for &k in &self.cores {
            n[crate::ip::kind_index(k)] += 1;
        }
        n
    }
}
