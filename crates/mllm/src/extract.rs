//! Lenient JSON extraction: models wrap JSON in code fences, prose, or both.

use serde_json::Value;

/// The JSON value in a model's answer: the whole text if it parses, else the first fenced code
/// block that parses, else the first balanced `{...}` or `[...]` that parses. Returns a message
/// saying what was tried when nothing parses.
///
/// ```
/// use mllm_search_mllm::extract::extract_json;
/// let v = extract_json("Sure! Here it is:\n```json\n{\"a\": 1}\n```\nHope that helps.").unwrap();
/// assert_eq!(v["a"], 1);
/// let v = extract_json("The answer is {\"b\": [1, 2]} as requested.").unwrap();
/// assert_eq!(v["b"][1], 2);
/// assert!(extract_json("no json here").is_err());
/// ```
pub fn extract_json(text: &str) -> Result<Value, String> {
    let trimmed = text.trim();
    if let Ok(v) = serde_json::from_str::<Value>(trimmed) {
        return Ok(v);
    }
    // Fenced blocks: ```json ... ``` or ``` ... ```.
    let mut rest = trimmed;
    while let Some(start) = rest.find("```") {
        let after = &rest[start + 3..];
        let body_start = after.find('\n').map_or(0, |i| i + 1);
        let Some(end) = after[body_start..].find("```") else {
            break;
        };
        let body = &after[body_start..body_start + end];
        if let Ok(v) = serde_json::from_str::<Value>(body.trim()) {
            return Ok(v);
        }
        rest = &after[body_start + end + 3..];
    }
    // First balanced object or array that parses.
    let bytes = trimmed.as_bytes();
    for (i, &b) in bytes.iter().enumerate() {
        if b != b'{' && b != b'[' {
            continue;
        }
        if let Some(end) = balanced_end(trimmed, i)
            && let Ok(v) = serde_json::from_str::<Value>(&trimmed[i..=end])
        {
            return Ok(v);
        }
    }
    let preview: String = trimmed.chars().take(120).collect();
    Err(format!(
        "the answer contains no valid JSON (expected a JSON object; the answer starts {preview:?})"
    ))
}

/// Index of the bracket closing the one at `start`, skipping strings.
fn balanced_end(s: &str, start: usize) -> Option<usize> {
    let mut depth = 0i32;
    let mut in_str = false;
    let mut escape = false;
    for (i, c) in s[start..].char_indices() {
        if in_str {
            match c {
                _ if escape => escape = false,
                '\\' => escape = true,
                '"' => in_str = false,
                _ => {}
            }
            continue;
        }
        match c {
            '"' => in_str = true,
            '{' | '[' => depth += 1,
            '}' | ']' => {
                depth -= 1;
                if depth == 0 {
                    return Some(start + i);
                }
            }
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn braces_inside_strings_do_not_confuse() {
        let v = extract_json("x {\"reason\": \"a } b {\", \"n\": 2} y").unwrap();
        assert_eq!(v["n"], 2);
    }

    #[test]
    fn skips_broken_candidates() {
        let v = extract_json("{broken} then {\"ok\": true}").unwrap();
        assert_eq!(v["ok"], true);
    }
}
