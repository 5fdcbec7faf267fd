//! The 80 Table I scenarios as files: they load, their ids follow their paths, they validate
//! against the published JSON Schema, broken copies get messages naming the field and the line,
//! episodes are deterministic per seed, and a killed benchmark resumes to the same results.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::{Path, PathBuf};

use mllm_search_eval::EvalError;
use mllm_search_eval::bench::{
    BenchPlan, read_results, run_bench, table, table_csv, table_markdown,
};
use mllm_search_eval::runner::{EpisodeRecord, RunOptions, Site, run_episode};
use mllm_search_eval::scenario::{LoadedScenario, ScheduleType, load_scenario, parse_scenario};
use mllm_search_map::floorplan::Environment;
use mllm_search_mllm::offline::OfflineReasoner;
use mllm_search_planner::method::Method;
use serde_json::{Value, json};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn root() -> PathBuf {
    PathBuf::from(ROOT)
}

/// Every scenario file, sorted, as (environment folder, path).
fn scenario_files() -> Vec<(String, PathBuf)> {
    let mut out = Vec::new();
    for env in ["hospital", "office"] {
        let dir = root().join("scenarios").join(env);
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "yaml" || x == "yml"))
            .collect();
        files.sort();
        out.extend(files.into_iter().map(|f| (env.to_string(), f)));
    }
    out
}

fn load(rel: &str) -> LoadedScenario {
    let p = root().join(rel);
    load_scenario(&p).unwrap_or_else(|e| panic!("{e}"))
}

fn shifted_01_text() -> String {
    std::fs::read_to_string(root().join("scenarios/hospital/shifted-01.yaml")).unwrap()
}

fn fake_path() -> &'static Path {
    Path::new("broken/shifted-01.yaml")
}

/// `text` with `from` replaced by `to` exactly once (the edit must apply, or the test would
/// check nothing).
fn edit(text: &str, from: &str, to: &str) -> String {
    assert_eq!(
        text.matches(from).count(),
        1,
        "the edit {from:?} must match exactly once in shifted-01.yaml"
    );
    text.replacen(from, to, 1)
}

/// 1-based line of the first line containing `needle`.
fn line_containing(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("{needle:?} not in the text"))
        + 1
}

fn parse_err(text: &str) -> (EvalError, String) {
    match parse_scenario(fake_path(), text) {
        Ok(s) => panic!(
            "expected an error, but the scenario loaded (target in {:?})",
            s.target_region_at_start()
        ),
        Err(e) => {
            let shown = e.to_string();
            (e, shown)
        }
    }
}

/// Asserts a Field error with this field and line; returns its Display string.
fn field_err(text: &str, field: &str, line: usize) -> String {
    let (e, shown) = parse_err(text);
    match &e {
        EvalError::Field {
            path,
            line: l,
            field: f,
            ..
        } => {
            assert_eq!(f, field, "wrong field in: {shown}");
            assert_eq!(*l, Some(line), "wrong line in: {shown}");
            assert_eq!(path, fake_path());
        }
        other => panic!("expected a Field error for `{field}`, got {other:?}"),
    }
    let prefix = format!("broken/shifted-01.yaml:{line}: field `{field}`: ");
    assert!(
        shown.starts_with(&prefix),
        "{shown:?} should start with {prefix:?}"
    );
    shown
}

// ---------------------------------------------------------------------------------------------
// 1. The 80 files load, ids follow the file names, ten per environment and schedule type.

#[test]
fn all_80_scenarios_load_with_ids_from_their_paths() {
    let files = scenario_files();
    assert_eq!(files.len(), 80, "expected 80 scenario files");
    let mut ids: HashMap<String, PathBuf> = HashMap::new();
    let mut per_cell: BTreeMap<(String, ScheduleType), usize> = BTreeMap::new();
    let mut errors = Vec::new();
    for (env, f) in &files {
        let sc = match load_scenario(f) {
            Ok(sc) => sc,
            Err(e) => {
                errors.push(e.to_string());
                continue;
            }
        };
        let stem = f.file_stem().unwrap().to_str().unwrap();
        let s = &sc.scenario;
        assert_eq!(s.id, format!("{env}-{stem}"), "id of {}", f.display());
        assert_eq!(s.environment, *env, "environment of {}", f.display());
        assert_eq!(sc.env.name, *env, "resolved environment of {}", f.display());
        // The file name starts with the schedule type: shifted-01.yaml is a shifted scenario.
        let kind = stem.rsplit_once('-').unwrap().0;
        assert_eq!(
            kind,
            s.schedule_type.key(),
            "schedule_type of {}",
            f.display()
        );
        assert!(
            sc.target_region_at_start().is_some(),
            "{}: target nowhere at the start",
            f.display()
        );
        if let Some(prev) = ids.insert(s.id.clone(), f.clone()) {
            panic!(
                "id {} is used by {} and {}",
                s.id,
                prev.display(),
                f.display()
            );
        }
        *per_cell.entry((env.clone(), s.schedule_type)).or_default() += 1;
    }
    assert!(
        errors.is_empty(),
        "scenarios that do not load:\n{}",
        errors.join("\n")
    );
    assert_eq!(ids.len(), 80);
    for env in ["hospital", "office"] {
        for t in ScheduleType::ALL {
            assert_eq!(
                per_cell.get(&(env.to_string(), t)).copied().unwrap_or(0),
                10,
                "scenarios of {env} / {}",
                t.key()
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 2. Every scenario validates against schemas/scenario.schema.json.
//
// `mllm_search_mllm::schema::validate` supports `type`, `properties`, `required`,
// `additionalProperties: false`, `items`, `minItems`, `maxItems`, `enum`, `minimum`, `maximum`
// and `minLength`, and ignores every other keyword. The scenario schema also uses `$ref` into
// `$defs`, `oneOf` (robot_start), `pattern` (clock times, id) and `exclusiveMinimum`. So the
// test (a) inlines every `$ref` before calling the project's validator, and (b) checks
// `oneOf`, `pattern` and `exclusiveMinimum` itself in a second walk over value and schema.
// `pattern` is checked with hand-written matchers for the two patterns the schema has today;
// any other pattern makes the test fail, so it cannot silently go unchecked.

fn schema() -> Value {
    let text = std::fs::read_to_string(root().join("schemas/scenario.schema.json")).unwrap();
    let raw: Value = serde_json::from_str(&text).unwrap();
    // The file and the copy compiled into the binary (`mllm-search schema scenario`) agree.
    let compiled: Value =
        serde_json::from_str(mllm_search_eval::scenario::SCENARIO_SCHEMA).unwrap();
    assert_eq!(raw, compiled);
    let defs = raw["$defs"].clone();
    inline_refs(&raw, &defs, 0)
}

/// The schema with every `{"$ref": "#/$defs/NAME"}` replaced by the (inlined) definition.
fn inline_refs(s: &Value, defs: &Value, depth: usize) -> Value {
    assert!(depth < 32, "recursive $ref in the scenario schema");
    match s {
        Value::Object(m) => {
            if let Some(r) = m.get("$ref") {
                let r = r.as_str().expect("$ref is a string");
                let name = r
                    .strip_prefix("#/$defs/")
                    .unwrap_or_else(|| panic!("unsupported $ref {r:?}"));
                let def = defs
                    .get(name)
                    .unwrap_or_else(|| panic!("$ref {r:?} names no definition"));
                return inline_refs(def, defs, depth + 1);
            }
            Value::Object(
                m.iter()
                    .filter(|(k, _)| k.as_str() != "$defs")
                    .map(|(k, v)| (k.clone(), inline_refs(v, defs, depth + 1)))
                    .collect(),
            )
        }
        Value::Array(a) => {
            Value::Array(a.iter().map(|v| inline_refs(v, defs, depth + 1)).collect())
        }
        other => other.clone(),
    }
}

fn is_clock(s: &str) -> bool {
    // ^([01][0-9]|2[0-3]):[0-5][0-9]$
    let b = s.as_bytes();
    b.len() == 5
        && b[2] == b':'
        && ((matches!(b[0], b'0' | b'1') && b[1].is_ascii_digit())
            || (b[0] == b'2' && (b'0'..=b'3').contains(&b[1])))
        && (b'0'..=b'5').contains(&b[3])
        && b[4].is_ascii_digit()
}

fn matches_pattern(pattern: &str, s: &str) -> bool {
    match pattern {
        "^([01][0-9]|2[0-3]):[0-5][0-9]$" => is_clock(s),
        "^[A-Za-z0-9_.-]+$" => {
            !s.is_empty()
                && s.chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_.-".contains(c))
        }
        other => panic!("the test has no matcher for the schema pattern {other:?}; add one"),
    }
}

/// The keywords the project's validator ignores: `oneOf`, `pattern`, `exclusiveMinimum`.
fn extra_checks(v: &Value, s: &Value, path: &str) -> Result<(), String> {
    let mllm = mllm_search_mllm::schema::validate;
    if let Some(Value::Array(options)) = s.get("oneOf") {
        let ok: Vec<usize> = options
            .iter()
            .enumerate()
            .filter(|(_, o)| mllm(v, o).is_ok() && extra_checks(v, o, path).is_ok())
            .map(|(i, _)| i)
            .collect();
        if ok.len() != 1 {
            return Err(format!(
                "{path} matches {} of the oneOf alternatives {ok:?}, not exactly one",
                ok.len()
            ));
        }
    }
    if let (Some(p), Some(text)) = (s.get("pattern").and_then(Value::as_str), v.as_str())
        && !matches_pattern(p, text)
    {
        return Err(format!("{path} is {text:?}, which does not match {p}"));
    }
    if let (Some(min), Some(x)) = (
        s.get("exclusiveMinimum").and_then(Value::as_f64),
        v.as_f64(),
    ) && x <= min
    {
        return Err(format!(
            "{path} is {x}, not above the exclusive minimum {min}"
        ));
    }
    if let (Value::Object(map), Some(props)) = (v, s.get("properties").and_then(Value::as_object)) {
        for (k, child) in map {
            if let Some(cs) = props.get(k) {
                extra_checks(child, cs, &format!("{path}.{k}"))?;
            }
        }
    }
    if let (Value::Array(items), Some(is)) = (v, s.get("items")) {
        for (i, item) in items.iter().enumerate() {
            extra_checks(item, is, &format!("{path}[{i}]"))?;
        }
    }
    Ok(())
}

fn schema_check(v: &Value, schema: &Value) -> Result<(), String> {
    mllm_search_mllm::schema::validate(v, schema)?;
    extra_checks(v, schema, "$")
}

#[test]
fn every_scenario_validates_against_the_json_schema() {
    let schema = schema();
    assert!(
        !schema.to_string().contains("$ref"),
        "every $ref should be inlined"
    );
    let mut errors = Vec::new();
    for (_, f) in scenario_files() {
        let text = std::fs::read_to_string(&f).unwrap();
        let v: Value =
            serde_saphyr::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        if let Err(e) = schema_check(&v, &schema) {
            errors.push(format!("{}: {e}", f.display()));
        }
    }
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}

#[test]
fn the_resolved_schema_rejects_what_it_should() {
    // Without this, a schema check that accepted everything would pass the test above.
    let schema = schema();
    let good: Value = serde_saphyr::from_str(&shifted_01_text()).unwrap();
    schema_check(&good, &schema).unwrap();
    let bad = |f: &dyn Fn(&mut Value), needle: &str| {
        let mut v = good.clone();
        f(&mut v);
        let e = schema_check(&v, &schema).expect_err(needle);
        assert!(e.contains(needle), "{e:?} should contain {needle:?}");
    };
    bad(&|v| v["qeury"] = json!("typo"), "qeury");
    bad(
        &|v| {
            v["target"].as_object_mut().unwrap().remove("name");
        },
        "$.target",
    );
    bad(
        &|v| v["target"]["itinerary"][1]["where"] = json!("icu"),
        "where",
    );
    bad(
        &|v| v["distractors"][0]["itinerary"] = json!([]),
        "fewer than 1",
    );
    bad(&|v| v["schedule_type"] = json!("mostly"), "mostly");
    bad(&|v| v["start_time"] = json!("9:5"), "$.start_time");
    bad(&|v| v["start_time"] = json!("24:00"), "$.start_time");
    bad(
        &|v| v["target"]["itinerary"][2]["to"] = json!("12:60"),
        "$.target.itinerary[2].to",
    );
    bad(&|v| v["id"] = json!("hospital shifted"), "$.id");
    bad(&|v| v["time_limit_min"] = json!(0), "$.time_limit_min");
    bad(
        &|v| v["robot_start"] = json!({"region": "icu", "waypoint": 3}),
        "oneOf",
    );
    bad(&|v| v["robot_start"] = json!({"waypoint": 0}), "oneOf");
    // And these are fine.
    for start in [json!({"waypoint": 4}), json!({"x": 1.5, "y": -2})] {
        let mut v = good.clone();
        v["robot_start"] = start;
        schema_check(&v, &schema).unwrap();
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Broken copies of hospital/shifted-01.yaml get useful messages.

#[test]
fn the_unbroken_copy_parses() {
    let sc = parse_scenario(fake_path(), &shifted_01_text()).unwrap();
    assert_eq!(sc.scenario.id, "hospital-shifted-01");
    assert_eq!(sc.target_region_at_start(), Some("icu"));
    assert_eq!(sc.start_min, 10 * 60 + 10);
}

#[test]
fn unknown_region_names_field_value_regions_and_line() {
    let original = shifted_01_text();
    let line = line_containing(&original, "{region: icu, from: \"09:55\"");
    let text = edit(
        &original,
        "{region: icu, from: \"09:55\"",
        "{region: icu2, from: \"09:55\"",
    );
    let shown = field_err(&text, "target.itinerary[1].region", line);
    assert!(
        shown.contains("\"icu2\" is not a region of hospital"),
        "{shown}"
    );
    let env = Environment::builtin("hospital").unwrap();
    assert!(env.regions.len() >= 10);
    let listed = shown.split("the regions are ").nth(1).expect(&shown);
    let listed: Vec<&str> = listed.split(", ").map(str::trim).collect();
    let ids: Vec<&str> = env.regions.iter().map(|r| r.id.as_str()).collect();
    assert_eq!(listed, ids, "{shown}");
}

#[test]
fn a_region_can_be_named_by_its_display_name() {
    let text = edit(
        &shifted_01_text(),
        "{region: icu, from: \"09:55\"",
        "{region: ICU, from: \"09:55\"",
    );
    let sc = parse_scenario(fake_path(), &text).unwrap();
    assert_eq!(sc.target_region_at_start(), Some("icu"));
}

#[test]
fn a_typo_in_a_key_is_a_syntax_error_naming_it() {
    let original = shifted_01_text();
    let line = line_containing(&original, "query: >-");
    let text = edit(&original, "query: >-", "qeury: >-");
    let (e, shown) = parse_err(&text);
    assert!(matches!(e, EvalError::Syntax { .. }), "{e:?}");
    assert!(shown.starts_with("broken/shifted-01.yaml: "), "{shown}");
    assert!(shown.contains("unknown field `qeury`"), "{shown}");
    // The parser's message carries the position of the bad key and what was expected.
    assert!(shown.contains(&format!("line {line} column 1")), "{shown}");
    assert!(shown.contains("`query`"), "{shown}");
}

#[test]
fn typos_in_nested_keys_are_named_with_their_line() {
    let original = shifted_01_text();
    for (from, to, key, expected) in [
        (
            "{region: patient_ward, from: \"08:30\"",
            "{region: patient_ward, form: \"08:30\"",
            "form",
            "`from`",
        ),
        (
            "{role: doctor, clothing: white coat, accessories: [stethoscope]}",
            "{role: doctor, clothes: white coat, accessories: [stethoscope]}",
            "clothes",
            "`clothing`",
        ),
    ] {
        let line = line_containing(&original, from);
        let (e, shown) = parse_err(&edit(&original, from, to));
        assert!(matches!(e, EvalError::Syntax { .. }), "{e:?}");
        assert!(shown.contains(&format!("unknown field `{key}`")), "{shown}");
        assert!(shown.contains(&format!("line {line} column")), "{shown}");
        assert!(shown.contains(expected), "{shown}");
    }
}

#[test]
fn a_bad_time_names_start_time() {
    let original = shifted_01_text();
    let line = line_containing(&original, "start_time:");
    let text = edit(&original, "start_time: \"10:10\"", "start_time: \"9:5\"");
    let shown = field_err(&text, "start_time", line);
    assert!(shown.contains("\"9:5\" is not a time"), "{shown}");
    assert!(shown.contains("HH:MM"), "{shown}");
}

#[test]
fn a_bad_stay_time_names_the_stay() {
    let original = shifted_01_text();
    let line = line_containing(&original, "to: \"12:30\"");
    let text = edit(&original, "to: \"12:30\"", "to: \"12:3O\"");
    let shown = field_err(&text, "target.itinerary[2].to", line);
    assert!(shown.contains("\"12:3O\" is not a time"), "{shown}");
}

#[test]
fn stays_out_of_order_are_rejected() {
    // The ICU stay now starts at 09:40, before the ward round ends at 09:52.
    let text = edit(
        &shifted_01_text(),
        "{region: icu, from: \"09:55\"",
        "{region: icu, from: \"09:40\"",
    );
    let (e, shown) = parse_err(&text);
    match &e {
        EvalError::Field { field, .. } => assert_eq!(field, "target.itinerary", "{shown}"),
        other => panic!("expected a Field error, got {other:?}"),
    }
    assert!(
        shown.contains("stay 1 (icu) starts at 09:40 before stay 0 ends at 09:52"),
        "{shown}"
    );
    // A stay that ends before it starts.
    let text = edit(&shifted_01_text(), "to: \"12:30\"", "to: \"11:00\"");
    let (_, shown) = parse_err(&text);
    assert!(shown.contains("field `target.itinerary`"), "{shown}");
    assert!(
        shown.contains("stay 2 (exam_rooms) ends at 11:00 before it starts at 11:25"),
        "{shown}"
    );
}

#[test]
fn a_near_object_must_be_in_its_region() {
    let original = shifted_01_text();
    let needle = "after the code blue, near: bed}";
    let line = line_containing(&original, needle);
    let text = edit(
        &original,
        needle,
        "after the code blue, near: vending machine}",
    );
    let shown = field_err(&text, "target.itinerary[1].near", line);
    assert!(
        shown.contains("there is no \"vending machine\" in icu; its objects are "),
        "{shown}"
    );
    // The list is of the ICU's objects: the bed she really stands by is among them.
    let objects = shown.split("its objects are ").nth(1).unwrap();
    assert!(objects.split(", ").any(|o| o == "bed"), "{shown}");
    assert!(!objects.contains("vending machine"), "{shown}");
}

#[test]
fn schedule_type_none_takes_no_user_schedule() {
    let original = shifted_01_text();
    let line = line_containing(&original, "user_schedule:");
    let text = edit(&original, "schedule_type: shifted", "schedule_type: none");
    let shown = field_err(&text, "user_schedule", line);
    assert!(
        shown.contains("schedule_type none gives the robot no schedule"),
        "{shown}"
    );
    // And the other way: a shifted scenario needs one.
    let mut text = String::new();
    let mut skipping = false;
    for l in original.lines() {
        if l.starts_with("user_schedule:") {
            skipping = true;
            continue;
        }
        if skipping && l.starts_with("  - ") {
            continue;
        }
        skipping = false;
        text.push_str(l);
        text.push('\n');
    }
    let (_, shown) = parse_err(&text);
    assert!(shown.contains("field `user_schedule`"), "{shown}");
    assert!(shown.contains("schedule_type shifted needs"), "{shown}");
}

#[test]
fn the_target_must_be_somewhere_at_the_start_time() {
    let original = shifted_01_text();
    // The first stay begins at 08:30 (line 16, the first "08:30" in the file).
    let line = line_containing(&original, "from: \"08:30\"");
    let text = edit(&original, "start_time: \"10:10\"", "start_time: \"07:00\"");
    let shown = field_err(&text, "target.itinerary[0].from", line);
    assert!(
        shown.contains("Dr. Maya Rivera is nowhere at the start time 07:00"),
        "{shown}"
    );
}

#[test]
fn unknown_robot_start_region_is_named() {
    let original = shifted_01_text();
    let line = line_containing(&original, "robot_start:");
    let text = edit(&original, "{region: main_lobby}", "{region: front_door}");
    let shown = field_err(&text, "robot_start.region", line);
    assert!(
        shown.contains("\"front_door\" is not a region of hospital"),
        "{shown}"
    );
    assert!(shown.contains("main_lobby, elevator_lobby"), "{shown}");
}

// Regressions: bugs found while writing these tests, now fixed. Each asserts the behaviour
// docs/scenarios.md promises.

/// The line is the field's own, even when the bad value also appears earlier (here "bed" in the
/// query "lab results for bed 2" on line 11).
#[test]

fn regression_line_of_a_near_error_in_a_distractor() {
    let original = shifted_01_text();
    let needle = "activity: waiting, near: chair}";
    let line = line_containing(&original, needle);
    let text = edit(&original, needle, "activity: waiting, near: bed}");
    field_err(&text, "distractors[2].itinerary[0].near", line);
}

/// Itinerary-order errors point into the target block, not at the query line that also names
/// the person.
#[test]

fn regression_line_of_an_out_of_order_itinerary() {
    let original = shifted_01_text();
    let text = edit(
        &original,
        "{region: icu, from: \"09:55\"",
        "{region: icu, from: \"09:40\"",
    );
    let (e, shown) = parse_err(&text);
    let EvalError::Field { line, .. } = e else {
        panic!("{shown}")
    };
    let line = line.expect("a line");
    let target = line_containing(&original, "target:");
    let user_schedule = line_containing(&original, "user_schedule:");
    assert!(
        (target..user_schedule).contains(&line),
        "line {line} is outside the target block {target}..{user_schedule}: {shown}"
    );
}

/// Times are exactly what the schema's `^([01][0-9]|2[0-3]):[0-5][0-9]$` allows: "+9:30",
/// "9:30a" and "9:305" are rejected (start times between 09:30 and 09:52, when everyone is
/// somewhere, so nothing else rejects them).
#[test]

fn regression_malformed_times_are_rejected() {
    let mut accepted = Vec::new();
    for bad in ["+9:30", "9:30a", "9:305", "+9:45"] {
        assert!(!is_clock(bad));
        let text = edit(
            &shifted_01_text(),
            "start_time: \"10:10\"",
            &format!("start_time: \"{bad}\""),
        );
        match parse_scenario(fake_path(), &text) {
            Ok(sc) => accepted.push(format!("{bad:?} as minute {}", sc.start_min)),
            Err(e) => assert!(e.to_string().contains("field `start_time`"), "{e}"),
        }
    }
    assert!(accepted.is_empty(), "start_time accepted: {accepted:?}");
}

/// A typo inside `robot_start` is named with the keys expected (region, waypoint, x, y), not
/// serde's "data did not match any variant of untagged enum".
#[test]

fn regression_typo_in_robot_start_is_named() {
    let text = edit(
        &shifted_01_text(),
        "{region: main_lobby}",
        "{regoin: main_lobby}",
    );
    let (_, shown) = parse_err(&text);
    assert!(shown.contains("line 8"), "{shown}");
    assert!(
        shown.contains("regoin") && shown.contains("region") && shown.contains("waypoint"),
        "{shown}"
    );
}

// ---------------------------------------------------------------------------------------------
// 4. Episodes are deterministic per seed.

#[test]
fn episodes_are_deterministic_per_seed() {
    let sc = load("scenarios/hospital/shifted-01.yaml");
    let site = Site::build(&sc.env).unwrap();
    let run = |seed: u64| {
        let opts = RunOptions {
            method: Method::MllmSearch,
            seed,
            ..RunOptions::default()
        };
        run_episode(&sc, &site, &OfflineReasoner, &opts).unwrap()
    };
    let (r1, t1) = run(7);
    let (r2, t2) = run(7);
    assert_eq!(r1, r2);
    assert_eq!(t1.robot_path, t2.robot_path);
    assert_eq!(t1.people_paths, t2.people_paths);
    assert_eq!(t1.decisions, t2.decisions);
    assert_eq!(t1, t2);
    assert_eq!(r1.seed, 7);
    assert_eq!(r1.scenario, "hospital-shifted-01");
    assert_eq!(r1.method, Method::MllmSearch);
    assert!(r1.calls > 0, "the offline reasoner was never asked");
    assert!(!t1.robot_path.is_empty() && !t1.decisions.is_empty());
    assert_eq!(t1.people_paths.len(), 1 + sc.scenario.distractors.len());
    // Other seeds place people (or walk) differently; at least one of these must differ.
    let start = |t: &mllm_search_sim::episode::EpisodeTrace| -> Vec<(f64, f64)> {
        t.people_paths.iter().map(|p| p[0]).collect()
    };
    let differs: Vec<u64> = [1u64, 2, 3]
        .into_iter()
        .filter(|&s| {
            let (_, t) = run(s);
            start(&t) != start(&t1) || t.robot_path != t1.robot_path
        })
        .collect();
    assert!(
        !differs.is_empty(),
        "seeds 1, 2 and 3 all gave the episode of seed 7"
    );
}

// ---------------------------------------------------------------------------------------------
// 5. A killed benchmark resumes to the same records, file and table.

fn same_f64(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// Equal up to the last bits of a float: records that went through results.jsonl lose up to an
/// ULP (see `bug_results_jsonl_does_not_round_trip_floats`), everything else must be exact.
fn close_f64(a: f64, b: f64) -> bool {
    same_f64(a, b) || (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

fn assert_same_record(a: &EpisodeRecord, b: &EpisodeRecord) {
    let strip = |r: &EpisodeRecord| {
        let mut r = r.clone();
        r.result.path_length_m = 0.0;
        r.result.shortest_path_m = 0.0;
        r.result.search_time_s = 0.0;
        r.result.time_limit_s = 0.0;
        r
    };
    assert_eq!(strip(a), strip(b), "record {:?} changed", a.key());
    let (x, y) = (&a.result, &b.result);
    for (name, p, q) in [
        ("path_length_m", x.path_length_m, y.path_length_m),
        ("shortest_path_m", x.shortest_path_m, y.shortest_path_m),
        ("search_time_s", x.search_time_s, y.search_time_s),
        ("time_limit_s", x.time_limit_s, y.time_limit_s),
    ] {
        assert!(close_f64(p, q), "record {:?}: {name} {p} vs {q}", a.key());
    }
}

#[test]
fn a_killed_bench_resumes_to_the_same_results() {
    let out = std::env::temp_dir().join(format!(
        "mllm-search-eval-bench-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap()
            .as_nanos()
    ));
    std::fs::remove_dir_all(&out).ok();
    let scenarios = [
        "scenarios/hospital/shifted-01.yaml",
        "scenarios/office/complete-01.yaml",
        "scenarios/hospital/none-01.yaml",
    ]
    .map(load);
    let methods = [Method::MllmSearch, Method::RandomWalk];
    let plan = BenchPlan {
        scenarios: &scenarios,
        methods: &methods,
        seeds: 1,
        out: &out,
        options: RunOptions::default(),
        pictures: false,
        jobs: 2,
        fresh: false,
        plan_maps: Default::default(),
    };
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let progress = |done: usize, total: usize, _: &EpisodeRecord| {
        assert!(done <= total && total == 6);
        calls.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    };
    let first = run_bench(&plan, &OfflineReasoner, &progress).unwrap();
    assert_eq!(calls.swap(0, std::sync::atomic::Ordering::SeqCst), 6);
    assert_eq!(first.len(), 6);
    // Plan order: scenario, then method, then seed.
    let keys: Vec<(String, Method, u64)> = first.iter().map(|r| r.key()).collect();
    let want: Vec<(String, Method, u64)> = scenarios
        .iter()
        .flat_map(|s| methods.iter().map(|&m| (s.scenario.id.clone(), m, 0)))
        .collect();
    assert_eq!(keys, want);
    assert!(!out.join("episodes").exists(), "pictures were off");

    let results = out.join("results.jsonl");
    let text = std::fs::read_to_string(&results).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 6, "{text}");
    let (read, bad) = read_results(&results).unwrap();
    assert_eq!(bad, 0);
    let mut by_key: HashMap<_, _> = first.iter().map(|r| (r.key(), r.clone())).collect();
    for r in &read {
        // What the file holds is what was returned (up to the ULPs lost in the file).
        assert_same_record(r, by_key.get(&r.key()).expect("a planned episode"));
    }
    // Killed while writing the third line.
    let cut = format!(
        "{}\n{}\n{}",
        lines[0],
        lines[1],
        &lines[2][..lines[2].len() / 2]
    );
    std::fs::write(&results, &cut).unwrap();
    let (kept, bad) = read_results(&results).unwrap();
    assert_eq!((kept.len(), bad), (2, 1));

    let second = run_bench(&plan, &OfflineReasoner, &progress).unwrap();
    assert_eq!(
        calls.load(std::sync::atomic::Ordering::SeqCst),
        4,
        "only the missing episodes run"
    );
    assert_eq!(second.len(), 6);
    assert_eq!(
        second.iter().map(|r| r.key()).collect::<Vec<_>>(),
        want,
        "same keys, same order"
    );
    for (a, b) in first.iter().zip(&second) {
        assert_same_record(a, b);
    }
    let text = std::fs::read_to_string(&results).unwrap();
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 6, "{text}");
    assert_eq!(lines.iter().collect::<HashSet<_>>().len(), 6, "{text}");
    let (read, bad) = read_results(&results).unwrap();
    assert_eq!(bad, 0);
    for r in &read {
        assert_same_record(r, &by_key.remove(&r.key()).expect("each key once"));
    }
    assert!(
        by_key.is_empty(),
        "missing from results.jsonl: {:?}",
        by_key.keys()
    );

    // The table from the resumed run is the table from the first (st_min is NaN for cells
    // without a success, so not with ==; and up to the ULPs lost in results.jsonl).
    let (t1, t2) = (table(&first), table(&second));
    assert_eq!(t1.keys().collect::<Vec<_>>(), t2.keys().collect::<Vec<_>>());
    for (k, a) in &t1 {
        let b = &t2[k];
        assert_eq!(a.n, b.n, "{k:?}");
        for (x, y) in [
            (a.sr, b.sr),
            (a.spl, b.spl),
            (a.st_min, b.st_min),
            (a.st_all_min, b.st_all_min),
        ] {
            assert!(close_f64(x, y), "{k:?}: {a:?} vs {b:?}");
        }
    }
    assert_eq!(table_markdown(&t1), table_markdown(&t2));
    assert_eq!(table_csv(&t1), table_csv(&t2));
    assert_eq!(
        t1.len(),
        2 * 3,
        "methods x (environment, schedule type) cells"
    );
    // The table read back from the file alone is the same too.
    assert_eq!(table_csv(&table(&read)), table_csv(&t1));
    // Other settings must not resume into these results; --fresh starts over.
    let other = BenchPlan {
        options: RunOptions {
            max_reasks: 1,
            ..RunOptions::default()
        },
        ..plan
    };
    let e = run_bench(&other, &OfflineReasoner, &|_, _, _| {}).unwrap_err();
    assert!(
        matches!(e, EvalError::Mismatch { .. }) && e.to_string().contains("--fresh"),
        "{e}"
    );
    let fresh = BenchPlan {
        fresh: true,
        ..other
    };
    let again = run_bench(&fresh, &OfflineReasoner, &|_, _, _| {}).unwrap();
    assert_eq!(again.len(), 6);
    std::fs::remove_dir_all(&out).ok();
}

/// results.jsonl round-trips floats exactly (serde_json's `float_roundtrip`), so a resumed
/// benchmark's records equal an uninterrupted run's: 189.11948811440814 used to read back as
/// 189.11948811440817.
#[test]
fn regression_results_jsonl_round_trips_floats() {
    let record: EpisodeRecord = serde_json::from_value(json!({
        "scenario": "hospital-shifted-01", "environment": "hospital", "schedule_type": "shifted",
        "method": "random-walk", "seed": 0, "model": "offline-reasoner/1",
        "result": {"success": true, "path_length_m": 189.119_488_114_408_14_f64,
                   "shortest_path_m": 51.12332809559348_f64, "search_time_s": 478.20000002899906_f64,
                   "time_limit_s": 2700.0, "reasoning_calls": 5},
        "calls": 5, "usage": {"prompt_tokens": 1207, "completion_tokens": 84},
        "fallbacks": 0, "error": null
    }))
    .unwrap();
    let dir =
        std::env::temp_dir().join(format!("mllm-search-eval-roundtrip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("results.jsonl");
    std::fs::write(&path, serde_json::to_string(&record).unwrap() + "\n").unwrap();
    let (read, bad) = read_results(&path).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(bad, 0);
    assert_eq!(read, vec![record]);
}
