//! Reading schedule and database lines for where a person is, by rule: the offline reasoner's
//! likelihood. Written for the plain English of schedules, bookings and event logs ("10:00-11:30
//! ward round in the ICU", "11:20 Operating Room: complications; Dr. Weber expects to close
//! around 13:30", "Staff Lounge closed for cleaning", "round moved to 14:00", "all-hands moved
//! to the Conference Room from the Cafeteria"); it is no language model and misreads what these
//! patterns miss.
//!
//! Per (line, region) the rules give one piece of evidence:
//!
//! | the line | score |
//! |---|---|
//! | says the region is closed, cancelled, empty, under renovation | 0 (rules the region out) |
//! | moves the person or their activity away from it ("from the X", "instead of X", "moved to 14:00", "postponed", "finished", "left") | 1 |
//! | moves them into it ("moved to the X", "relocated to X", "now in X") | 10 |
//! | has a time window holding the current time | 10 |
//! | a report (not the schedule) whose window starts within 15 minutes | 8 |
//! | a report of an event at a clock time in the last three hours | 10 |
//! | a window or time that has passed or not begun | 3 |
//! | names the region without a time | 6 |
//!
//! A line counts when it names the person (any line when the query names nobody); a line that
//! does not name them but shares two or more content words with the query (the errand: "the
//! birthday cake", "the adrenaline delivery") counts at most 6. Per region: a rule-out wins, then
//! the best report placing the person there now, then a move-away, then the best of the rest.
//! Across regions, reports beat the schedule: of the regions at 10, those whose evidence is
//! freshest (a report's clock time; the schedule counts as oldest) keep 10, the others get 8.

use crate::rag::tokens;

/// Minutes since midnight of "HH:MM".
pub fn minutes(t: &str) -> Option<u32> {
    let (h, m) = t.trim().split_once(':')?;
    let (h, m) = (
        h.trim().parse::<u32>().ok()?,
        m.get(..2).unwrap_or(m).trim().parse::<u32>().ok()?,
    );
    (h < 24 && m < 60).then_some(h * 60 + m)
}

fn is_clock(b: &[u8], k: usize) -> bool {
    k + 5 <= b.len()
        && b[k].is_ascii_digit()
        && b[k + 1].is_ascii_digit()
        && b[k + 2] == b':'
        && b[k + 3].is_ascii_digit()
        && b[k + 4].is_ascii_digit()
        && (k == 0 || !b[k - 1].is_ascii_digit())
}

/// Time windows "HH:MM-HH:MM" (or "HH:MM to HH:MM", en dash) in a text, as minutes, and the
/// single clock times outside them.
pub fn times(text: &str) -> (Vec<(u32, u32)>, Vec<u32>) {
    let t = text
        .replace(" to ", "-")
        .replace(['\u{2013}', '\u{2014}'], "-");
    let b = t.as_bytes();
    let (mut wins, mut clocks) = (Vec::new(), Vec::new());
    let mut i = 0;
    while i + 5 <= b.len() {
        if is_clock(b, i) {
            // Matches on ASCII bytes only, so the slices fall on character boundaries.
            let a = minutes(&t[i..i + 5]);
            if i + 11 <= b.len()
                && b[i + 5] == b'-'
                && is_clock(b, i + 6)
                && let (Some(a), Some(c)) = (a, minutes(&t[i + 6..i + 11]))
            {
                wins.push((a, c));
                i += 11;
                continue;
            }
            if let Some(a) = a {
                clocks.push(a);
            }
            i += 5;
            continue;
        }
        i += 1;
    }
    (wins, clocks)
}

/// Whether `text` names the region: its full name, or all of its words ("west patient ward"
/// names "Patient Ward (West)"). Returns the byte offset of the first mention.
pub fn mention(text: &str, name: &str) -> Option<usize> {
    let t = text.to_lowercase();
    let n = name.to_lowercase();
    if let Some(k) = t.find(&n) {
        return Some(k);
    }
    let bare: String = n
        .chars()
        .filter(|c| c.is_alphanumeric() || *c == ' ')
        .collect();
    if let Some(k) = t.find(bare.trim()) {
        return Some(k);
    }
    let words: Vec<String> = tokens(&n);
    let tw = tokens(&t);
    if !words.is_empty() && words.iter().all(|w| tw.contains(w)) {
        return words.iter().filter_map(|w| t.find(w.as_str())).min();
    }
    None
}

/// Name tokens of the person sought: capitalised words of the query that do not start a
/// sentence and are not titles or region words ("Find Dr. Maya Rivera" gives maya, rivera).
pub fn person_names(query: &str, region_names: &[String]) -> Vec<String> {
    const TITLES: [&str; 9] = [
        "dr", "mr", "mrs", "ms", "prof", "nurse", "father", "sister", "st",
    ];
    let region_words: Vec<String> = region_names.iter().flat_map(|r| tokens(r)).collect();
    let mut out: Vec<String> = Vec::new();
    let mut sentence_start = true;
    for raw in query.split_whitespace() {
        let word: String = raw
            .chars()
            .filter(|c| c.is_alphanumeric() || *c == '\'')
            .collect();
        let w = word.trim_end_matches("'s").to_string();
        let lower = w.to_lowercase();
        let capital = w.chars().next().is_some_and(char::is_uppercase)
            && w.chars().skip(1).any(char::is_lowercase);
        let title = TITLES.contains(&lower.as_str());
        if capital && !sentence_start && !title && !region_words.contains(&lower) && w.len() > 1 {
            out.push(lower);
        }
        sentence_start = !title
            && (raw.ends_with('.')
                || raw.ends_with('!')
                || raw.ends_with('?')
                || raw.ends_with(':'));
    }
    out.dedup();
    out
}

/// A piece of evidence about one region.
#[derive(Clone, Debug, PartialEq)]
pub struct Evidence {
    /// Likelihood, 0-10.
    pub score: f64,
    /// Minutes-since-midnight of the report behind it; -1 for the schedule (a plan, oldest).
    pub fresh: i64,
    /// Whether it comes from a report (not the schedule) placing the person there now.
    pub report_now: bool,
    /// Why, quoting the line.
    pub why: String,
}

const CLOSED: [&str; 9] = [
    "closed",
    "cancelled",
    "canceled",
    "renovation",
    "out of service",
    "out of order",
    "empty",
    "not in",
    "unavailable",
];

const AWAY: [&str; 12] = [
    "postponed",
    "moved to ",
    "rescheduled",
    "finished",
    "has left",
    " left ",
    "ended",
    "no longer",
    "checked out",
    "discharged",
    "went to",
    "is over",
];

const FROM: [&str; 6] = [
    "from the ",
    "from ",
    "instead of the ",
    "instead of ",
    "away from ",
    "out of the ",
];
const INTO: [&str; 9] = [
    "moved to the ",
    "moved to ",
    "moved into the ",
    "relocated to the ",
    "relocated to ",
    "now in the ",
    "now in ",
    "held in the ",
    "instead in the ",
];

/// The clause of `line` around byte offset `at` (split at ';' and sentence ends).
fn clause(line: &str, at: usize) -> &str {
    let start = line[..at].rfind([';', '.']).map_or(0, |k| k + 1);
    let end = line[at..].find(';').map_or(line.len(), |k| at + k);
    &line[start..end]
}

/// Evidence from one line for one region, if the line says something about it.
fn line_evidence(
    line: &str,
    region: &str,
    names: &[String],
    query_words: &[String],
    now: Option<u32>,
) -> Option<Evidence> {
    let lower = line.to_lowercase();
    let at = mention(line, region)?;
    let plan = lower.contains("'s schedule:");
    let about = names.is_empty() || tokens(line).iter().any(|w| names.contains(w));
    let region_words = tokens(region);
    let shared = {
        let mut s: Vec<String> = tokens(line)
            .into_iter()
            .filter(|w| {
                w.len() > 3
                    && query_words.contains(w)
                    && !region_words.contains(w)
                    && minutes(w).is_none()
            })
            .collect();
        s.sort();
        s.dedup();
        s.len()
    };
    let related = !about && shared >= 2;
    let c = clause(&lower, at.min(lower.len()));
    let quote = line.trim();
    if CLOSED.iter().any(|w| c.contains(w)) {
        return Some(Evidence {
            score: 0.0,
            fresh: i64::MAX,
            report_now: false,
            why: format!("\"{quote}\" rules it out"),
        });
    }
    if !about && !related {
        return None;
    }
    let before = &lower[..at.min(lower.len())];
    let region_l = region.to_lowercase();
    let (wins, clocks) = times(line);
    let report_time = clocks
        .iter()
        .copied()
        .filter(|&t| now.is_none_or(|n| t <= n))
        .max();
    let cap = |e: Evidence| {
        if related {
            Evidence {
                score: e.score.min(6.0),
                report_now: false,
                ..e
            }
        } else {
            e
        }
    };
    if INTO.iter().any(|p| before.ends_with(p)) {
        let fresh = report_time.map_or(now.unwrap_or(0) as i64, |t| t as i64);
        return Some(cap(Evidence {
            score: 10.0,
            fresh,
            report_now: !plan,
            why: format!("\"{quote}\" moves the person into {region_l}"),
        }));
    }
    if FROM.iter().any(|p| before.ends_with(p)) || AWAY.iter().any(|w| c.contains(w)) {
        return Some(cap(Evidence {
            score: 1.0,
            fresh: -1,
            report_now: false,
            why: format!("\"{quote}\" moves the person or the activity away"),
        }));
    }
    if let Some(n) = now {
        if let Some(&(a, _)) = wins.iter().find(|&&(a, b)| a <= n && n < b) {
            let fresh = if plan {
                -1
            } else {
                report_time.unwrap_or(a) as i64
            };
            return Some(cap(Evidence {
                score: 10.0,
                fresh,
                report_now: !plan,
                why: format!("\"{quote}\" places the person here now"),
            }));
        }
        if !plan && let Some(&(a, _)) = wins.iter().find(|&&(a, _)| a > n && a <= n + 15) {
            return Some(cap(Evidence {
                score: 8.0,
                fresh: report_time.unwrap_or(a) as i64,
                report_now: true,
                why: format!("\"{quote}\" expects the person here shortly"),
            }));
        }
        if !plan
            && wins.is_empty()
            && let Some(t) = report_time
            && n - t <= 180
        {
            return Some(cap(Evidence {
                score: 10.0,
                fresh: t as i64,
                report_now: true,
                why: format!(
                    "\"{quote}\" reports the person here since {:02}:{:02}",
                    t / 60,
                    t % 60
                ),
            }));
        }
    }
    if !wins.is_empty() || !clocks.is_empty() {
        return Some(cap(Evidence {
            score: 3.0,
            fresh: -1,
            report_now: false,
            why: format!("\"{quote}\" names it, but not for now"),
        }));
    }
    Some(cap(Evidence {
        score: 6.0,
        fresh: -1,
        report_now: false,
        why: format!("\"{quote}\" names it without a time"),
    }))
}

/// The evidence for every region (in `regions` order) from the query and context lines at
/// minute `now`; `None` where nothing names the region.
pub fn region_evidence(
    query: &str,
    context: &[String],
    regions: &[String],
    now: Option<u32>,
) -> Vec<Option<Evidence>> {
    let names = person_names(query, regions);
    let query_words: Vec<String> = tokens(query)
        .into_iter()
        .filter(|w| !names.contains(w))
        .collect();
    let lines: Vec<&str> = std::iter::once(query)
        .chain(context.iter().map(String::as_str))
        .collect();
    let mut out: Vec<Option<Evidence>> = regions
        .iter()
        .map(|r| {
            let ev: Vec<Evidence> = lines
                .iter()
                .filter_map(|l| line_evidence(l, r, &names, &query_words, now))
                .collect();
            if let Some(e) = ev.iter().find(|e| e.score == 0.0) {
                return Some(e.clone());
            }
            if let Some(e) = ev
                .iter()
                .filter(|e| e.report_now)
                .max_by(|a, b| a.score.total_cmp(&b.score).then(a.fresh.cmp(&b.fresh)))
            {
                return Some(e.clone());
            }
            if let Some(e) = ev.iter().find(|e| e.score == 1.0) {
                return Some(e.clone());
            }
            ev.into_iter()
                .max_by(|a, b| a.score.total_cmp(&b.score).then(a.fresh.cmp(&b.fresh)))
        })
        .collect();
    let freshest = out
        .iter()
        .flatten()
        .filter(|e| e.score >= 10.0)
        .map(|e| e.fresh)
        .max();
    if let Some(f) = freshest {
        for e in out.iter_mut().flatten() {
            if e.score >= 10.0 && e.fresh < f {
                e.score = 8.0;
                e.why.push_str("; a fresher report points elsewhere");
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn regions() -> Vec<String> {
        [
            "Main Lobby",
            "ICU",
            "Exam Rooms",
            "Operating Room",
            "Recovery Ward",
            "Staff Lounge",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect()
    }

    fn best(query: &str, ctx: &[&str], now: &str) -> String {
        let ctx: Vec<String> = ctx.iter().map(|s| s.to_string()).collect();
        let r = regions();
        let ev = region_evidence(query, &ctx, &r, minutes(now));
        let k = (0..r.len())
            .max_by(|&a, &b| {
                let s = |i: usize| ev[i].as_ref().map_or(-1.0, |e| e.score);
                s(a).total_cmp(&s(b)).then(b.cmp(&a))
            })
            .unwrap();
        r[k].clone()
    }

    #[test]
    fn windows_and_clocks_are_told_apart() {
        assert_eq!(
            times("10:00-11:30 round; seen 09:55"),
            (vec![(600, 690)], vec![595])
        );
        assert_eq!(times("from 08:00 to 09:00"), (vec![(480, 540)], vec![]));
    }

    #[test]
    fn names_skip_sentence_starts_and_titles() {
        let r = regions();
        assert_eq!(
            person_names("Deliver the box to Dr. Isabel Reyes, the physician.", &r),
            vec!["isabel", "reyes"]
        );
        assert_eq!(person_names("Find Nurse Ito in the ICU.", &r), vec!["ito"]);
    }

    #[test]
    fn the_schedule_places_the_person_now() {
        let q = "Find Dr. Rivera.";
        let ctx = [
            "Dr. Rivera's schedule: 09:00-10:00 ward round in the Recovery Ward",
            "Dr. Rivera's schedule: 10:00-12:00 clinic in the Exam Rooms",
        ];
        assert_eq!(best(q, &ctx, "10:30"), "Exam Rooms");
    }

    #[test]
    fn a_fresh_report_beats_the_schedule() {
        let q = "Find Dr. Lukas Weber.";
        let ctx = [
            "Dr. Lukas Weber's schedule: 08:00-11:30 surgery in the Operating Room",
            "Dr. Lukas Weber's schedule: 12:30-14:00 post-op rounds in the Recovery Ward",
            "11:20 Operating Room: complications; Dr. Lukas Weber expects to close around 13:30.",
            "Recovery Ward 11:40: Dr. Weber's post-op round moved to 14:00.",
        ];
        assert_eq!(best(q, &ctx, "12:30"), "Operating Room");
    }

    #[test]
    fn closures_and_moves_rule_regions_out() {
        let q = "Find Omar Farouk, an engineer.";
        let ctx = [
            "Omar Farouk's schedule: 10:00-11:00 all-hands in the Staff Lounge",
            "09:30 facilities: the all-hands moved to the ICU from the Staff Lounge; Omar Farouk presents.",
        ];
        assert_eq!(best(q, &ctx, "10:15"), "ICU");
        let closed: Vec<String> = [
            "Omar Farouk's schedule: 10:00-11:00 coffee in the Staff Lounge",
            "Staff Lounge closed for renovation.",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let ev = region_evidence(q, &closed, &regions(), minutes("10:15"));
        assert_eq!(ev[5].as_ref().unwrap().score, 0.0);
    }

    #[test]
    fn an_errand_links_a_line_that_does_not_name_the_person() {
        let q = "Find Dr. Lindqvist; he went for coffee and birthday cake after his clinic.";
        let ctx = [
            "Staff Lounge 15:00: birthday cake for Nurse Costa, coffee for all staff.",
            "Exam Rooms: Dr. Lindqvist's clinic finished at 15:00.",
        ];
        assert_eq!(best(q, &ctx, "15:15"), "Staff Lounge");
    }
}
