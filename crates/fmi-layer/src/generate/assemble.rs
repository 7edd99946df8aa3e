//! A model's source XML assembled into its complete FMI 2.0 modelDescription.
//!
//! The source is an FMI 2.0 modelDescription with three differences, so that what several
//! models share is declared once and what is a position is not written by hand:
//! - `<Include block="B" prefix="p_"/>` in ModelVariables stands for the variables of the
//!   block `<dir>/blocks/B.xml` (a `<Block name="B">` with its `<ModelVariables>` and,
//!   optionally, `<TypeDefinitions>`), each name with the prefix, and each `$name` in the
//!   block's text (its descriptions) as the prefixed name; a block's types are added to the
//!   model's TypeDefinitions once however often it is included; an include may give some
//!   of its variables start values of their own (`start="canopy=5 V_s=7"`, unprefixed
//!   names), so that each of two canopies has the model's default design;
//! - no ScalarVariable has a valueReference: the generator numbers them by position (1, 2, ...;
//!   see `variables::check_position`);
//! - ModelStructure's `Unknown`s and a Real's `derivative` name variables (`name="F_D"`,
//!   `dependencies="V x"`, `derivative="V"`) instead of giving their indices.

use super::fail;
use std::collections::HashMap;
use std::path::Path;

/// One `<Include>` of a block, as the assembled ModelVariables hold it.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Included {
    /// The block's name (its file `blocks/<block>.xml`).
    pub(super) block: String,
    /// The prefix of its variables' names.
    pub(super) prefix: String,
    /// The 0-based position of its first variable among the model's.
    pub(super) first: usize,
    /// How many variables it has.
    pub(super) len: usize,
}

/// The complete modelDescription and the blocks it includes.
pub(super) struct Assembled {
    pub(super) xml: String,
    pub(super) includes: Vec<Included>,
}

/// The text between `<tag>` and `</tag>` in `s`, with its byte range; None if absent.
fn section<'a>(s: &'a str, tag: &str) -> Option<(usize, usize, &'a str)> {
    let open = format!("<{tag}>");
    let start = s.find(&open)? + open.len();
    let end = start + s[start..].find(&format!("</{tag}>"))?;
    Some((start, end, &s[start..end]))
}

/// The value of attribute `name` in the tag text `tag` (from after `<Element`).
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    tag[start..].split('"').next()
}

/// The text of `block`'s file in `dir`: its variables and its SimpleTypes.
struct Block {
    variables: String,
    types: String,
    units: Vec<String>,
}

fn read_block(dir: &Path, name: &str) -> Block {
    let path = dir.join("blocks").join(format!("{name}.xml"));
    println!("cargo:rerun-if-changed={}", path.display());
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| fail(format!("block {name}: {}: {e}", path.display())));
    if !text.contains(&format!("<Block name=\"{name}\">")) {
        fail(format!("{}: not <Block name=\"{name}\">", path.display()));
    }
    let (_, _, variables) = section(&text, "ModelVariables")
        .unwrap_or_else(|| fail(format!("{}: no ModelVariables", path.display())));
    let types = section(&text, "TypeDefinitions").map_or("", |s| s.2);
    let units = variables
        .split(" unit=\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .map(String::from)
        .collect();
    let lines = |s: &str| s.trim_start_matches('\n').trim_end().to_string() + "\n";
    Block {
        variables: lines(variables),
        types: if types.trim().is_empty() {
            String::new()
        } else {
            lines(types)
        },
        units,
    }
}

/// `text` with every `$name` as `<prefix>name`.
fn expand_refs(text: &str, prefix: &str, block: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find('$') {
        out.push_str(&rest[..at]);
        rest = &rest[at + 1..];
        if !rest.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
            fail(format!("block {block}: a $ that names no variable"));
        }
        out.push_str(prefix);
    }
    out.push_str(rest);
    out
}

/// The block's variables with `prefix` on every name and `$` reference.
fn prefixed(b: &Block, block: &str, prefix: &str) -> String {
    let named = b.variables.replace(
        "<ScalarVariable name=\"",
        &format!("<ScalarVariable name=\"{prefix}"),
    );
    expand_refs(&named, prefix, block)
}

/// The block's variables `text` with the start value of one of them replaced, as `set`
/// (`name=value`, the name prefixed) says.
fn with_start(text: &str, set: &str, block: &str) -> String {
    let (name, value) = set
        .split_once('=')
        .unwrap_or_else(|| fail(format!("block {block}: start {set:?} is not name=value")));
    let head = format!("<ScalarVariable name=\"{name}\"");
    let at = text
        .find(&head)
        .unwrap_or_else(|| fail(format!("block {block}: start for {name}, which it lacks")));
    let end = at + text[at..].find("</ScalarVariable>").unwrap_or(0);
    let el = &text[at..end];
    let key = " start=\"";
    let from = el
        .find(key)
        .unwrap_or_else(|| fail(format!("block {block}: {name} has no start value")))
        + key.len();
    let to = from + el[from..].find('"').unwrap_or(0);
    format!("{}{value}{}", &text[..at + from], &text[at + to..])
}

/// The `<Include .../>` elements of `vars` replaced by their blocks' variables; the blocks
/// included, in order, with their types.
fn expand_includes(dir: &Path, vars: &str, model_xml: &str) -> (String, Vec<Included>, String) {
    let (mut out, mut includes, mut types) = (String::new(), Vec::new(), String::new());
    let mut read: HashMap<String, Block> = HashMap::new();
    let mut rest = vars;
    while let Some(at) = rest.find("<Include ") {
        out.push_str(&rest[..at]);
        let end = at
            + rest[at..]
                .find("/>")
                .unwrap_or_else(|| fail("<Include> not closed".into()));
        let tag = &rest[at..end];
        rest = &rest[end + 2..];
        let block = attr(tag, "block").unwrap_or_else(|| fail(format!("{tag}: no block")));
        let prefix = attr(tag, "prefix").unwrap_or_else(|| fail(format!("{tag}: no prefix")));
        if !read.contains_key(block) {
            let b = read_block(dir, block);
            for unit in &b.units {
                if !model_xml.contains(&format!("<Unit name=\"{unit}\"")) {
                    fail(format!("block {block} needs the unit {unit:?} declared"));
                }
            }
            types.push_str(&b.types);
            read.insert(block.to_string(), b);
        }
        let mut text = prefixed(&read[block], block, prefix);
        for set in attr(tag, "start").unwrap_or("").split_whitespace() {
            text = with_start(&text, &format!("{prefix}{set}"), block);
        }
        includes.push(Included {
            block: block.to_string(),
            prefix: prefix.to_string(),
            first: out.matches("<ScalarVariable ").count(),
            len: text.matches("<ScalarVariable ").count(),
        });
        out.push_str(text.trim_start_matches(' ').trim_end_matches('\n'));
    }
    out.push_str(rest);
    (out, includes, types)
}

/// Every ScalarVariable numbered by position (`valueReference` after its name); the map of
/// names to 1-based positions.
fn number(vars: &str) -> (String, HashMap<String, usize>) {
    let mut positions = HashMap::new();
    let mut pieces = vars.split("<ScalarVariable ");
    let mut out = pieces.next().unwrap_or("").to_string();
    for (i, piece) in pieces.enumerate() {
        let tag = piece.split('>').next().unwrap_or("");
        let name = tag
            .strip_prefix("name=\"")
            .and_then(|s| s.split('"').next())
            .unwrap_or_else(|| {
                fail(format!(
                    "a ScalarVariable's first attribute is its name: {tag}"
                ))
            })
            .to_string();
        if tag.contains("valueReference=") {
            fail(format!(
                "{name}: the generator numbers the variables; a source gives no valueReference"
            ));
        }
        let after = "name=\"".len() + name.len() + 1;
        out += &format!(
            "<ScalarVariable {} valueReference=\"{}\"{}",
            &piece[..after],
            i + 1,
            &piece[after..]
        );
        if positions.insert(name.clone(), i + 1).is_some() {
            fail(format!("two variables are named {name}"));
        }
    }
    (out, positions)
}

/// The index of the variable `name`.
fn index_of(positions: &HashMap<String, usize>, name: &str, what: &str) -> usize {
    *positions
        .get(name)
        .unwrap_or_else(|| fail(format!("{what} names {name:?}, which is no variable")))
}

/// Attribute `key` of every `<element ...>` in `text` mapped by `f`.
fn map_attr(text: &str, element: &str, key: &str, f: impl Fn(&str) -> String) -> String {
    let open = format!("<{element} ");
    let pat = format!(" {key}=\"");
    let mut pieces = text.split(&open);
    let mut out = pieces.next().unwrap_or("").to_string();
    for piece in pieces {
        out.push_str(&open);
        let tag_end = piece.find('>').unwrap_or(piece.len());
        // the attribute first (no space before it) or after a space
        let first = piece.starts_with(&pat[1..]).then_some(0);
        match first.or_else(|| piece[..tag_end].find(&pat).map(|at| at + 1)) {
            Some(at) => {
                let start = at + pat.len() - 1;
                let end = start + piece[start..].find('"').unwrap_or(0);
                out += &format!(
                    "{}{}{}",
                    &piece[..start],
                    f(&piece[start..end]),
                    &piece[end..]
                );
            }
            None => out.push_str(piece),
        }
    }
    out
}

/// The `<Unknown .../>` elements of each list in `ms` in ascending index order (the
/// standard's rule; a source cannot know the positions the generator gives).
fn sorted(ms: &str) -> String {
    let mut out = ms.to_string();
    for list in ["Outputs", "Derivatives", "InitialUnknowns"] {
        let Some((start, end, body)) = section(&out, list) else {
            continue;
        };
        let mut unknowns: Vec<(usize, &str)> = body
            .split("<Unknown ")
            .skip(1)
            .map(|u| {
                let el = &u[..u.find("/>").map_or(u.len(), |e| e + 2)];
                let index = attr(&format!(" {el}"), "index").and_then(|i| i.parse().ok());
                (index.unwrap_or(0), el)
            })
            .collect();
        unknowns.sort_by_key(|u| u.0);
        let lines: String = unknowns
            .iter()
            .map(|(_, el)| format!("\n      <Unknown {el}"))
            .collect();
        out = format!("{}{lines}\n    {}", &out[..start], &out[end..]);
    }
    out
}

/// ModelStructure with every name as its index, each list in index order.
fn structure(ms: &str, positions: &HashMap<String, usize>) -> String {
    if ms.contains(" index=\"") {
        fail("ModelStructure names its unknowns (name=\"...\"), not their indices".into());
    }
    let ms = map_attr(ms, "Unknown", "dependencies", |deps| {
        let each = deps.split_whitespace();
        let ix: Vec<String> = each
            .map(|d| index_of(positions, d, "dependencies").to_string())
            .collect();
        ix.join(" ")
    });
    let ms = map_attr(&ms, "Unknown", "name", |n| {
        index_of(positions, n, "ModelStructure").to_string()
    });
    sorted(&ms.replace("<Unknown name=\"", "<Unknown index=\""))
}

/// The model's TypeDefinitions with `types` added (or created before what follows it).
fn with_types(xml: &str, types: &str) -> String {
    if types.trim().is_empty() {
        return xml.to_string();
    }
    if let Some((_, end, _)) = section(xml, "TypeDefinitions") {
        let line = xml[..end].rfind('\n').map_or(end, |n| n + 1);
        return format!("{}{types}{}", &xml[..line], &xml[line..]);
    }
    let next = [
        "  <LogCategories>",
        "  <DefaultExperiment",
        "  <ModelVariables>",
    ]
    .iter()
    .find_map(|t| xml.find(t))
    .unwrap_or_else(|| fail("no ModelVariables".into()));
    let el = format!("  <TypeDefinitions>\n{types}  </TypeDefinitions>\n\n");
    format!("{}{el}{}", &xml[..next], &xml[next..])
}

/// Assembles the source `src` of a model in `dir` (see the module's documentation).
pub(super) fn assemble(src: &str, dir: &Path) -> Assembled {
    let (start, end, vars) =
        section(src, "ModelVariables").unwrap_or_else(|| fail("no ModelVariables".into()));
    let (vars, includes, types) = expand_includes(dir, vars, src);
    let (vars, positions) = number(&vars);
    let vars = map_attr(&vars, "Real", "derivative", |state| {
        index_of(&positions, state, "derivative").to_string()
    });
    let (ms_start, ms_end, ms) =
        section(src, "ModelStructure").unwrap_or_else(|| fail("no ModelStructure".into()));
    let xml = format!(
        "{}{vars}{}{}{}",
        &src[..start],
        &src[end..ms_start],
        structure(ms, &positions),
        &src[ms_end..]
    );
    Assembled {
        xml: with_types(&xml, &types),
        includes,
    }
}

#[cfg(test)]
mod tests;
