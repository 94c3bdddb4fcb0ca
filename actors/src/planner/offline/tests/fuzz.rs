//! The planner never panics and never returns an invalid plan, whatever it is given.

use aquachat_runtime::plan::validate;

use super::*;

/// A small deterministic generator (xorshift64*), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const PIECES: &[&str] = &[
    "inspect",
    "the",
    "net",
    "cage-1",
    "cage",
    "2",
    "-3",
    "1.5m",
    "metres",
    "every",
    "and",
    "then",
    "before that",
    "but first",
    "after",
    ",",
    ".",
    "?",
    "north-east",
    "surface",
    "top",
    "bottom",
    "left",
    "spiral",
    "zigzag",
    "orbit",
    "holes",
    "fouling",
    "kelp",
    "take a picture",
    "report",
    "hold",
    "for",
    "seconds",
    "half",
    "a",
    "and a half",
    "x",
    "y",
    "depth",
    "z",
    "don't",
    "except",
    "twice",
    "again",
    "home",
    "come up",
    "go",
    "to",
    "at",
    "from",
    "away",
    "ft",
    "in",
    "cm",
    "999999999999",
    "0",
    "0.0001",
    "point",
    "(",
    ")",
    "=",
    "first",
    "second",
    "all",
    "cages",
    "ñandú",
    "🦀",
    "\u{0301}",
    "\u{200b}",
    "Ω",
    "١٢٣",
    "ǅ",
    "ﬁ",
    "ß",
    "İ",
    "\t",
    "\n",
    "",
    "'",
    "’",
    "—",
    "&",
    "+",
    "#",
    "no",
    "dive",
    "500",
    "minutes",
    "as close as possible",
];

fn odd_char(rng: &mut Rng) -> char {
    let ranges: [(u32, u32); 6] = [
        (0x20, 0x7e),
        (0xa0, 0x24f),
        (0x300, 0x36f),
        (0x400, 0x4ff),
        (0x1f300, 0x1f6ff),
        (0x2000, 0x206f),
    ];
    let (lo, hi) = ranges[rng.below(ranges.len())];
    char::from_u32(lo + (rng.next() % u64::from(hi - lo + 1)) as u32).unwrap_or('?')
}

fn command(rng: &mut Rng) -> String {
    let mut s = String::new();
    let n = rng.below(24);
    for _ in 0..n {
        if rng.below(4) == 0 {
            for _ in 0..rng.below(6) + 1 {
                s.push(odd_char(rng));
            }
        } else {
            s.push_str(PIECES[rng.below(PIECES.len())]);
        }
        if rng.below(3) != 0 {
            s.push(' ');
        }
    }
    s
}

fn check_one(planner: &OfflinePlanner, cmd: &str) {
    match planner.plan(cmd) {
        Ok(d) => {
            assert!(
                (0.0..=1.0).contains(&d.confidence),
                "{cmd:?}: {}",
                d.confidence
            );
            let plan = Plan {
                actions: d.actions.clone(),
                ..Plan::default()
            };
            let site = site_with(vec![
                cylinder("cage-1", 0.0, 0.0),
                cylinder("cage-2", 0.0, 20.0),
            ]);
            // A draft from the one-pen planner is also valid where both pens exist.
            assert!(
                validate(&plan, &site).is_empty(),
                "{cmd:?} gave an invalid plan"
            );
        }
        Err(r) => assert!(!r.reason.trim().is_empty(), "{cmd:?}: empty reason"),
    }
}

#[test]
fn never_panics_on_generated_input() {
    let planner = one_pen();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for _ in 0..4000 {
        let cmd = command(&mut rng);
        check_one(&planner, &cmd);
    }
}

#[test]
fn never_panics_on_edge_cases() {
    let planner = one_pen();
    let long_words = "inspect the net ".repeat(120);
    let too_long = "a".repeat(10_000);
    let numbers = "9".repeat(400);
    let cases = [
        "",
        " ",
        "\0",
        "?",
        "...",
        "-",
        "--5",
        "1e999 m",
        "inspect from 1e308 m",
        "hold for 99999999999999999999 hours",
        "go to x 1e400 y 2 depth 3",
        &long_words,
        &too_long,
        &numbers,
        "inspect from nan m",
        "x x x x x y y y z z z",
        "point point point 1 2",
        "the the the the",
        "and and and then then before that",
        "cage cage cage 1 2 3",
        "🦀🦀🦀 inspect 🦀",
        "İNSPECT THE NORTH SİDE",
        "ＩＮＳＰＥＣＴ",
    ];
    for cmd in cases {
        check_one(&planner, cmd);
    }
}
