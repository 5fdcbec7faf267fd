//! A JSON Schema validator for the subset the planners' schemas use: `type`, `properties`,
//! `required`, `additionalProperties: false`, `items`, `minItems`, `maxItems`, `enum`,
//! `minimum`, `maximum`, `minLength`. Unknown keywords are ignored (as the specification says).
//! Error messages give the JSON path, so a re-ask can tell the model exactly what to fix.

use serde_json::Value;

/// Checks `value` against `schema`; the first error found, with its path (`$.regions[2].score`).
///
/// ```
/// use mllm_search_mllm::schema::validate;
/// use serde_json::json;
/// let schema = json!({"type": "object", "required": ["n"], "properties": {"n": {"type": "integer", "minimum": 1}}});
/// assert!(validate(&json!({"n": 3}), &schema).is_ok());
/// let e = validate(&json!({"n": 0}), &schema).unwrap_err();
/// assert!(e.contains("$.n"));
/// ```
pub fn validate(value: &Value, schema: &Value) -> Result<(), String> {
    check(value, schema, "$")
}

fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "boolean",
        Value::Number(n) if n.is_i64() || n.is_u64() => "integer",
        Value::Number(_) => "number",
        Value::String(_) => "string",
        Value::Array(_) => "array",
        Value::Object(_) => "object",
    }
}

fn type_matches(v: &Value, t: &str) -> bool {
    match t {
        "number" => v.is_number(),
        "integer" => v.is_i64() || v.is_u64() || v.as_f64().is_some_and(|f| f.fract() == 0.0),
        other => type_name(v) == other,
    }
}

fn check(v: &Value, s: &Value, path: &str) -> Result<(), String> {
    let Some(s) = s.as_object() else {
        return Ok(());
    };
    if let Some(t) = s.get("type") {
        let ok = match t {
            Value::String(t) => type_matches(v, t),
            Value::Array(ts) => ts
                .iter()
                .filter_map(Value::as_str)
                .any(|t| type_matches(v, t)),
            _ => true,
        };
        if !ok {
            return Err(format!(
                "{path} should be of type {t}, but is {}",
                type_name(v)
            ));
        }
    }
    if let Some(Value::Array(options)) = s.get("enum")
        && !options.contains(v)
    {
        let list: Vec<String> = options.iter().map(|o| o.to_string()).collect();
        return Err(format!(
            "{path} is {v}, which is not one of {}",
            list.join(", ")
        ));
    }
    if let Some(x) = v.as_f64() {
        if let Some(min) = s.get("minimum").and_then(Value::as_f64)
            && x < min
        {
            return Err(format!("{path} is {x}, below the minimum {min}"));
        }
        if let Some(max) = s.get("maximum").and_then(Value::as_f64)
            && x > max
        {
            return Err(format!("{path} is {x}, above the maximum {max}"));
        }
    }
    if let (Some(text), Some(min)) = (v.as_str(), s.get("minLength").and_then(Value::as_u64))
        && (text.chars().count() as u64) < min
    {
        return Err(format!("{path} is shorter than {min} characters"));
    }
    if let Value::Object(map) = v {
        if let Some(Value::Array(req)) = s.get("required") {
            for r in req.iter().filter_map(Value::as_str) {
                if !map.contains_key(r) {
                    return Err(format!("{path} is missing the field {r:?}"));
                }
            }
        }
        let props = s.get("properties").and_then(Value::as_object);
        for (k, child) in map {
            match props.and_then(|p| p.get(k)) {
                Some(cs) => check(child, cs, &format!("{path}.{k}"))?,
                None => {
                    if s.get("additionalProperties") == Some(&Value::Bool(false)) {
                        return Err(format!(
                            "{path} has a field {k:?} that the schema does not allow"
                        ));
                    }
                }
            }
        }
    }
    if let Value::Array(items) = v {
        if let Some(min) = s.get("minItems").and_then(Value::as_u64)
            && (items.len() as u64) < min
        {
            return Err(format!(
                "{path} has {} items, fewer than {min}",
                items.len()
            ));
        }
        if let Some(max) = s.get("maxItems").and_then(Value::as_u64)
            && (items.len() as u64) > max
        {
            return Err(format!("{path} has {} items, more than {max}", items.len()));
        }
        if let Some(is) = s.get("items") {
            for (i, item) in items.iter().enumerate() {
                check(item, is, &format!("{path}[{i}]"))?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn nested_paths_and_keywords() {
        let schema = json!({
            "type": "object",
            "required": ["regions"],
            "additionalProperties": false,
            "properties": {"regions": {"type": "array", "minItems": 1, "items": {
                "type": "object", "required": ["region", "likelihood"],
                "properties": {"region": {"type": "string", "enum": ["Lobby", "ICU"]}, "likelihood": {"type": "number", "minimum": 0, "maximum": 10}}
            }}}
        });
        assert!(
            validate(
                &json!({"regions": [{"region": "ICU", "likelihood": 3.5}]}),
                &schema
            )
            .is_ok()
        );
        let e = validate(
            &json!({"regions": [{"region": "ICU", "likelihood": 11}]}),
            &schema,
        )
        .unwrap_err();
        assert!(
            e.contains("$.regions[0].likelihood") && e.contains("maximum"),
            "{e}"
        );
        let e = validate(
            &json!({"regions": [{"region": "Mars", "likelihood": 1}]}),
            &schema,
        )
        .unwrap_err();
        assert!(e.contains("Mars"), "{e}");
        let e = validate(&json!({"regions": [], "extra": 1}), &schema).unwrap_err();
        assert!(e.contains("extra") || e.contains("fewer"), "{e}");
        let e = validate(&json!({"regions": [{"likelihood": 1}]}), &schema).unwrap_err();
        assert!(e.contains("\"region\""), "{e}");
        let e = validate(&json!([1]), &schema).unwrap_err();
        assert!(e.contains("type"), "{e}");
    }
}
