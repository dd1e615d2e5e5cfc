//! Loop re-rolling for the emitted lane setup (see `lanes_gen.rs`).
//!
//! The lane emitter decides the counter-driven loops of the setup while emitting, so the
//! point loop comes out as nine copies of one block of code. Straight-line code that long
//! runs from the processor's legacy decoders instead of its decoded-instruction cache; a
//! loop of one copy does not. This pass finds the copies in the emitted text and writes
//! them back as a Rust loop, but only where the copies are the same code: the same
//! operations on the same kinds of operands, with the words a copy carries to the next
//! (the running sums, the counters, the cycles) as the loop's variables, the ROM words and
//! parameter words it reads at a fixed stride, and every other operand the same variable.
//! Anything else leaves the text as it was.

use std::fmt::Write;

/// The emitter's state each time the setup's single all-lanes path reaches a block.
#[derive(Clone, Debug)]
pub(crate) struct Snapshot {
    /// The block.
    pub(crate) at: u32,
    /// Length of the emitted text, variables, cycle variables and parameters so far.
    pub(crate) text: usize,
    pub(crate) vars: u32,
    pub(crate) cycles: u32,
    pub(crate) params: usize,
    /// The lane variable each slot holds (`None`: a fixed word or nothing).
    pub(crate) slots: Vec<Option<u32>>,
    /// The cycle variable of each phase (`None`: cycles fixed while emitting).
    pub(crate) cyc: [Option<u32>; 8],
}

/// One token of a copy, with its operands named relative to the copy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Tok {
    /// A variable the copy defines (its offset from the copy's first).
    Local(u32),
    /// The word a slot held when the copy began.
    Slot(usize),
    /// Any other variable.
    Global(u32),
    /// A cycle variable the copy defines, the cycles of a phase when it began, any other.
    CLocal(u32),
    CPhase(usize),
    CGlobal(u32),
    /// A parameter the copy reads (its offset from the copy's first), any other.
    PLocal(usize),
    PGlobal(usize),
}

/// The text of a copy cut into literal pieces and tokens.
fn tokens(s: &str, a: &Snapshot, b: &Snapshot) -> (Vec<String>, Vec<Tok>) {
    let carried = |v: u32| {
        a.slots
            .iter()
            .zip(&b.slots)
            .position(|(x, y)| *x == Some(v) && x != y)
    };
    let phase = |c: u32| {
        a.cyc
            .iter()
            .zip(&b.cyc)
            .position(|(x, y)| *x == Some(c) && x != y)
    };
    let (mut lits, mut toks) = (vec![String::new()], Vec::new());
    let bytes = s.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let prev_ident = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        let number_at = |j: usize| {
            let n = bytes[j..].iter().take_while(|b| b.is_ascii_digit()).count();
            (n > 0).then(|| (s[j..j + n].parse::<usize>().expect("digits"), n))
        };
        let tok = if prev_ident {
            None
        } else if (c == b'v' || c == b'c') && i + 1 < bytes.len() {
            number_at(i + 1).and_then(|(n, len)| {
                let after = bytes.get(i + 1 + len).copied().unwrap_or(b' ');
                if after.is_ascii_alphanumeric() || after == b'_' {
                    return None;
                }
                let n = n as u32;
                let t = if c == b'v' {
                    if (a.vars..b.vars).contains(&n) {
                        Tok::Local(n - a.vars)
                    } else if let Some(s) = carried(n) {
                        Tok::Slot(s)
                    } else {
                        Tok::Global(n)
                    }
                } else if (a.cycles..b.cycles).contains(&n) {
                    Tok::CLocal(n - a.cycles)
                } else if let Some(q) = phase(n) {
                    Tok::CPhase(q)
                } else {
                    Tok::CGlobal(n)
                };
                Some((t, 1 + len))
            })
        } else if s[i..].starts_with("p[") {
            number_at(i + 2).and_then(|(n, len)| {
                (bytes.get(i + 2 + len) == Some(&b']')).then(|| {
                    let t = if (a.params..b.params).contains(&n) {
                        Tok::PLocal(n - a.params)
                    } else {
                        Tok::PGlobal(n)
                    };
                    (t, 3 + len)
                })
            })
        } else {
            None
        };
        match tok {
            Some((t, len)) => {
                toks.push(t);
                lits.push(String::new());
                i += len;
            }
            None => {
                let ch = s[i..].chars().next().expect("a character");
                lits.last_mut().expect("a piece").push(ch);
                i += ch.len_utf8();
            }
        }
    }
    (lits, toks)
}

/// Per token of `first` (the first copy's), the stride at which a ROM word moves through
/// the later copies `others` (the k-th after the first), or `None` where the token is the
/// same in every copy; `None` overall when the copies differ otherwise.
fn strides<'a>(
    first: &[Tok],
    others: impl Iterator<Item = (usize, &'a [Tok])>,
    rom_vars: u32,
) -> Option<Vec<Option<usize>>> {
    let mut stride = vec![None; first.len()];
    for (k, t) in others {
        if t.len() != first.len() {
            return None;
        }
        for (j, (&x, &y)) in first.iter().zip(t).enumerate() {
            match (x, y) {
                (Tok::Global(a), Tok::Global(b)) if a != b => {
                    if a >= rom_vars || b >= rom_vars || b < a {
                        return None;
                    }
                    let d = (b - a) as usize;
                    if !d.is_multiple_of(k) || stride[j].is_some_and(|s| s != d / k) {
                        return None;
                    }
                    stride[j] = Some(d / k);
                }
                (x, y) if x == y => {}
                _ => return None,
            }
        }
    }
    Some(stride)
}

/// `text` (the setup's body, ending with its stores) with the longest run of alike copies
/// between the snapshots of one block written as a loop, or `None`; variables below
/// `rom_vars` are ROM words, `v{j}` being `rom[j]`.
pub(crate) fn reroll(text: &str, snaps: &[Snapshot], rom_vars: u32) -> Option<String> {
    // The block reached most often, with at least three copies after the first.
    let mut best: Option<Vec<&Snapshot>> = None;
    for s in snaps {
        let at: Vec<&Snapshot> = snaps.iter().filter(|t| t.at == s.at).collect();
        if at.len() >= 4 && best.as_ref().is_none_or(|b| at.len() > b.len()) {
            best = Some(at);
        }
    }
    let at = best?;
    // Copies 1.. (the first is left out: constants it emits serve the later ones).
    let copies: Vec<(Vec<String>, Vec<Tok>)> = at
        .windows(2)
        .skip(1)
        .map(|w| tokens(&text[w[0].text..w[1].text], w[0], w[1]))
        .collect();
    let n = copies.len();
    let (lits, first) = &copies[0];
    let stride = at[2].params - at[1].params;
    if at
        .windows(2)
        .skip(1)
        .any(|w| w[1].params - w[0].params != stride)
    {
        return None;
    }
    // Per token: the ROM word's stride where a global variable is a ROM word that moves.
    if copies.iter().any(|(l, _)| l != lits) {
        return None;
    }
    let rom_stride = strides(
        first,
        copies
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, (_, t))| (k, &t[..])),
        rom_vars,
    )?;
    // What a copy hands to the next: each carried slot's and phase's word at its end.
    let (a1, a2) = (at[1], at[2]);
    let slot_out: Vec<(usize, String)> = (0..a1.slots.len())
        .filter(|&s| a1.slots[s].is_some() && a1.slots[s] != a2.slots[s])
        .map(|s| (s, a2.slots[s]))
        .map(|(s, v)| v.map(|v| (s, format!("v{v}"))))
        .collect::<Option<_>>()?;
    let cyc_out: Vec<(usize, String)> = (0..8)
        .filter(|&q| a1.cyc[q].is_some() && a1.cyc[q] != a2.cyc[q])
        .map(|q| a2.cyc[q].map(|c| (q, format!("c{c}"))))
        .collect::<Option<_>>()?;
    // A carried word that starts a copy must be carried through every copy.
    for w in at.windows(2).skip(1) {
        for s in 0..w[0].slots.len() {
            let moved = w[0].slots[s].is_some() && w[0].slots[s] != w[1].slots[s];
            if moved != slot_out.iter().any(|&(t, _)| t == s) {
                return None;
            }
        }
        for q in 0..8 {
            let moved = w[0].cyc[q].is_some() && w[0].cyc[q] != w[1].cyc[q];
            if moved != cyc_out.iter().any(|&(t, _)| t == q) {
                return None;
            }
        }
    }
    // After the copies, only what the last one hands on may be read of them.
    let last = at[n + 1];
    let (_, tail) = tokens(&text[last.text..], at[1], last);
    let handed = |v: u32| last.slots.contains(&Some(v));
    let handed_c = |c: u32| last.cyc.contains(&Some(c));
    for t in &tail {
        match *t {
            Tok::Local(o) if !handed(at[1].vars + o) => return None,
            Tok::CLocal(o) if !handed_c(at[1].cycles + o) => return None,
            _ => {}
        }
    }
    // The loop, written from the first copy.
    let (a1v, a1c) = (a1.vars, a1.cycles);
    let render = |t: Tok, j: usize| match t {
        Tok::Local(o) => format!("v{}", a1v + o),
        Tok::Slot(s) => format!("s{s}"),
        Tok::Global(g) => match rom_stride.get(j).copied().flatten() {
            Some(d) => format!("rom[{g} + {d} * i]"),
            None => format!("v{g}"),
        },
        Tok::CLocal(o) => format!("c{}", a1c + o),
        Tok::CPhase(q) => format!("q{q}"),
        Tok::CGlobal(g) => format!("c{g}"),
        Tok::PLocal(o) => format!("p[{} + {stride} * i]", a1.params + o),
        Tok::PGlobal(k) => format!("p[{k}]"),
    };
    let mut out = String::from(&text[..a1.text]);
    for &(s, _) in &slot_out {
        let v = a1.slots[s].expect("a carried word");
        let _ = writeln!(out, "        let mut s{s} = v{v};");
    }
    for &(q, _) in &cyc_out {
        let c = a1.cyc[q].expect("carried cycles");
        let _ = writeln!(out, "        let mut q{q} = c{c};");
    }
    let _ = writeln!(out, "        for i in 0..{n} {{");
    let mut body = String::new();
    for (j, &t) in first.iter().enumerate() {
        body.push_str(&lits[j]);
        body.push_str(&render(t, j));
    }
    body.push_str(&lits[first.len()]);
    for line in body.lines() {
        let _ = writeln!(out, "    {line}");
    }
    // Every handed word is read before any is written (one may hand on another's). A
    // handed ROM word moves with the copy, as an operand does.
    let handed_toks = |w: &[&Snapshot]| {
        let words: Vec<String> = slot_out
            .iter()
            .map(|&(s, _)| w[1].slots[s].map(|v| format!("v{v}")))
            .chain(
                cyc_out
                    .iter()
                    .map(|&(q, _)| w[1].cyc[q].map(|c| format!("c{c}"))),
            )
            .collect::<Option<Vec<_>>>()?;
        Some(tokens(&words.join(" "), w[0], w[1]).1)
    };
    let copy_windows: Vec<&[&Snapshot]> = at.windows(2).skip(1).collect();
    let h1 = handed_toks(copy_windows[0])?;
    let hk: Vec<Vec<Tok>> = copy_windows[1..]
        .iter()
        .map(|w| handed_toks(w))
        .collect::<Option<_>>()?;
    let h_stride = strides(
        &h1,
        hk.iter().enumerate().map(|(k, t)| (k + 1, &t[..])),
        rom_vars,
    )?;
    let handed_next: Vec<String> = h1
        .iter()
        .enumerate()
        .map(|(j, &t)| match (t, h_stride[j]) {
            (Tok::Global(g), Some(d)) => format!("rom[{g} + {d} * i]"),
            (t, _) => render(t, usize::MAX),
        })
        .collect();
    let names: Vec<String> = slot_out
        .iter()
        .map(|(s, _)| format!("s{s}"))
        .chain(cyc_out.iter().map(|(q, _)| format!("q{q}")))
        .collect();
    let _ = writeln!(
        out,
        "            ({}) = ({});",
        names.join(", "),
        handed_next.join(", ")
    );
    let _ = writeln!(out, "        }}");
    for &(s, _) in &slot_out {
        let v = last.slots[s].expect("a carried word");
        let _ = writeln!(out, "        let v{v} = s{s};");
    }
    for &(q, _) in &cyc_out {
        let c = last.cyc[q].expect("carried cycles");
        let _ = writeln!(out, "        let c{c} = q{q};");
    }
    out.push_str(&text[last.text..]);
    Some(out)
}
