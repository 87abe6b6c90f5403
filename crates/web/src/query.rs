//! The query string of a request: `name=value` pairs, percent-decoded, in order.

/// The pairs of `query` (`a=1&b=x%2Cy` → `[("a", "1"), ("b", "x,y")]`); a name without `=`
/// has the empty value. Fails on a pair that is not UTF-8 once decoded, or on a bad `%` escape.
pub(crate) fn parse(query: &str) -> Result<Vec<(String, String)>, String> {
    query
        .split('&')
        .filter(|pair| !pair.is_empty())
        .map(|pair| {
            let (name, value) = pair.split_once('=').unwrap_or((pair, ""));
            Ok((decode(name)?, decode(value)?))
        })
        .collect()
}

/// Percent-decodes `text`, `+` meaning a space (HTML form encoding).
fn decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' => {
                let hex = bytes
                    .get(i + 1..i + 3)
                    .and_then(|h| std::str::from_utf8(h).ok())
                    .and_then(|h| u8::from_str_radix(h, 16).ok())
                    .ok_or_else(|| format!("bad percent escape in the query near '{text}'"))?;
                out.push(hex);
                i += 2;
            }
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8(out).map_err(|_| format!("the query parameter '{text}' is not UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_decode_in_order() {
        let pairs = parse("links=0.6%2C0.4&phi=-20&planar&x=a+b").expect("valid");
        let expected = [
            ("links", "0.6,0.4"),
            ("phi", "-20"),
            ("planar", ""),
            ("x", "a b"),
        ];
        assert_eq!(pairs.len(), expected.len());
        for ((n, v), (en, ev)) in pairs.iter().zip(expected) {
            assert_eq!((n.as_str(), v.as_str()), (en, ev));
        }
        assert!(parse("").expect("empty is fine").is_empty());
    }

    #[test]
    fn bad_escapes_are_refused() {
        assert!(parse("phi=%2").is_err());
        assert!(parse("phi=%zz").is_err());
        assert!(parse("phi=%ff").is_err());
    }
}
