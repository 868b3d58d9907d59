//! No import circles among the program's modules.
//!
//! A module that uses another which uses it back (directly or through others) cannot be
//! understood, tested or moved on its own. This test reads every file under `src/`, works
//! out which modules each one names, and fails naming every circle it finds.
//!
//! The graph has one node per file: `render::walls` for `src/render/walls.rs`, `render` for
//! `src/render/mod.rs`, and the DOS program's modules as `dos::vga` and so on (they are the
//! binary crate's, which reaches the core as `magic_rays::`). An inline module (`mod tests`,
//! `mod scancode`) belongs to its file. A file depends on a module when it names a path that
//! starts with `crate::`, `super::`, `self::`, `magic_rays::` or one of its own child
//! modules, in a `use` line (grouped trees such as `use crate::{a, b::c}` included) or
//! inline in the code (`crate::x::y(...)`); the path means the longest module it starts
//! with. Comments and string literals are skipped, so a doc link is not a dependency.
//!
//! The circles are found as the strongly connected components of the graph (Tarjan's
//! algorithm); for each, the shortest circle through its first module is named, with the
//! file and line of each step.

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::fs;
use std::path::Path;

/// The first place a dependency is named: file and line.
type Place = (String, usize);

/// Every module's dependencies, each with where it is first named.
type Graph = BTreeMap<String, BTreeMap<String, Place>>;

#[test]
fn no_module_is_part_of_an_import_circle() {
    let graph = read_graph(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"));
    assert!(
        graph.len() > 40 && graph.contains_key("dos::vga") && graph.contains_key("render::walls"),
        "the source tree was not read: {:?}",
        graph.keys().collect::<Vec<_>>()
    );
    let circles = circles(&graph);
    assert!(
        circles.is_empty(),
        "import circles among the modules:\n{}",
        circles.join("\n")
    );
}

#[test]
fn paths_are_found_in_grouped_uses_and_in_code_but_not_in_comments() {
    let modules: BTreeSet<String> = ["a", "a::b", "c", "d", "e", "f", "g", "h", "h::k"]
        .into_iter()
        .map(String::from)
        .collect();
    let source = "//! A doc that names crate::g::x.\n\
        use crate::{c, d::Thing, a::{b::{self, Other}}};\n\
        use super::e;\n\
        pub mod k;\n\
        fn f() { let _ = crate::f::value(); let _ = \"crate::g::x\"; k::go(); }\n\
        #[cfg(test)]\n\
        mod tests { use super::*; use super::super::g; }\n";
    let found: Vec<String> = dependencies(source, &["h".to_string()], &modules)
        .into_keys()
        .collect();
    assert_eq!(found, ["a::b", "c", "d", "e", "f", "g", "h", "h::k"]);
}

/// The graph of the modules under `src` (the library's and the DOS program's).
fn read_graph(src: &Path) -> Graph {
    let mut files = Vec::new();
    collect_files(src, src, &mut files);
    let modules: BTreeSet<String> = files.iter().map(|(module, _)| module.join("::")).collect();
    let mut graph = Graph::new();
    for (module, path) in &files {
        let text = fs::read_to_string(path).unwrap();
        let name = module.join("::");
        if name.is_empty() {
            continue;
        }
        let uses = dependencies(&text, module, &modules)
            .into_iter()
            .filter(|(used, _)| *used != name && !used.is_empty())
            .map(|(used, line)| {
                let shown = path.strip_prefix(src.parent().unwrap()).unwrap();
                (used, (shown.display().to_string(), line))
            })
            .collect();
        graph.insert(name, uses);
    }
    graph
}

/// Every `.rs` file under `dir`, with the module path it is (`lib.rs` and `main.rs` the
/// crate roots, the empty path).
fn collect_files(root: &Path, dir: &Path, out: &mut Vec<(Vec<String>, std::path::PathBuf)>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            collect_files(root, &path, out);
        } else if path.extension().is_some_and(|ext| ext == "rs") {
            let relative = path.strip_prefix(root).unwrap().with_extension("");
            let mut module: Vec<String> = relative
                .iter()
                .map(|part| part.to_string_lossy().into_owned())
                .collect();
            if matches!(
                module.last().map(String::as_str),
                Some("mod" | "lib" | "main")
            ) {
                module.pop();
            }
            out.push((module, path));
        }
    }
}

/// A piece of source text that matters to paths.
#[derive(Clone, Debug, PartialEq)]
enum Token {
    Ident(String),
    PathSep,
    Open,
    Close,
    Comma,
    Star,
    Semicolon,
    Other,
}

/// The tokens of `text` with their lines, comments and string and character literals left
/// out.
fn tokens(text: &str) -> Vec<(Token, usize)> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '\n' {
            line += 1;
            i += 1;
        } else if c.is_whitespace() {
            i += 1;
        } else if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            i += 2;
            while i < chars.len() && !(chars[i] == '*' && chars.get(i + 1) == Some(&'/')) {
                line += usize::from(chars[i] == '\n');
                i += 1;
            }
            i += 2;
        } else if c == '"' {
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                line += usize::from(chars[i] == '\n');
                i += if chars[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push((Token::Other, line));
        } else if c == '\'' {
            // A character literal ('x', '\n') or a lifetime ('a), which is left as it is.
            if next == Some('\\') {
                i += 2;
                while i < chars.len() && chars[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if chars.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1;
            }
            out.push((Token::Other, line));
        } else if c.is_alphanumeric() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push((Token::Ident(chars[start..i].iter().collect()), line));
        } else {
            let token = match (c, next) {
                (':', Some(':')) => {
                    i += 1;
                    Token::PathSep
                }
                ('{', _) => Token::Open,
                ('}', _) => Token::Close,
                (',', _) => Token::Comma,
                ('*', _) => Token::Star,
                (';', _) => Token::Semicolon,
                _ => Token::Other,
            };
            i += 1;
            out.push((token, line));
        }
    }
    out
}

/// The modules (among `modules`) that the source `text` of module `module` names, each with
/// the line it is first named on.
fn dependencies(
    text: &str,
    module: &[String],
    modules: &BTreeSet<String>,
) -> BTreeMap<String, usize> {
    let tokens = tokens(text);
    let children = child_modules(&tokens);
    // Inline modules open at these brace depths: `super` inside one climbs out of it first.
    let mut inline_depths: Vec<usize> = Vec::new();
    let mut depth = 0;
    let mut found = BTreeMap::new();
    let mut i = 0;
    while i < tokens.len() {
        let (token, line) = &tokens[i];
        let starts_path = i == 0 || tokens[i - 1].0 != Token::PathSep;
        match token {
            Token::Open => depth += 1,
            Token::Close => {
                depth -= 1;
                if inline_depths.last() == Some(&depth) {
                    inline_depths.pop();
                }
            }
            Token::Ident(word)
                if word == "mod"
                    && matches!(tokens.get(i + 2), Some((Token::Open, _)))
                    && matches!(tokens.get(i + 1), Some((Token::Ident(_), _))) =>
            {
                inline_depths.push(depth);
            }
            Token::Ident(word)
                if starts_path
                    && matches!(tokens.get(i + 1), Some((Token::PathSep, _)))
                    && (matches!(word.as_str(), "crate" | "super" | "self" | "magic_rays")
                        || children.contains(word)) =>
            {
                let mut paths = Vec::new();
                let end = use_tree(&tokens, i, Vec::new(), &mut paths);
                for path in paths {
                    if let Some(absolute) = resolve(&path, module, inline_depths.len()) {
                        let used = longest_module(&absolute, modules);
                        found.entry(used).or_insert(*line);
                    }
                }
                i = end;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    found
}

/// The names of the child modules a file declares in files of their own (`mod name;`).
fn child_modules(tokens: &[(Token, usize)]) -> BTreeSet<String> {
    tokens
        .windows(3)
        .filter_map(|window| match window {
            [
                (Token::Ident(word), _),
                (Token::Ident(name), _),
                (Token::Semicolon, _),
            ] if word == "mod" => Some(name.clone()),
            _ => None,
        })
        .collect()
}

/// Reads the path or use tree starting at token `i` (segments after `prefix`), adds every
/// full path it names to `out`, and returns the index of the first token after it.
fn use_tree(
    tokens: &[(Token, usize)],
    mut i: usize,
    mut prefix: Vec<String>,
    out: &mut Vec<Vec<String>>,
) -> usize {
    loop {
        match tokens.get(i).map(|(token, _)| token) {
            Some(Token::Ident(word)) => {
                if word != "self" || prefix.is_empty() {
                    prefix.push(word.clone());
                }
                i += 1;
            }
            Some(Token::Open) => {
                i += 1;
                while !matches!(
                    tokens.get(i).map(|(token, _)| token),
                    Some(Token::Close) | None
                ) {
                    i = use_tree(tokens, i, prefix.clone(), out);
                    if tokens.get(i).map(|(token, _)| token) == Some(&Token::Comma) {
                        i += 1;
                    }
                }
                return i + 1;
            }
            Some(Token::Star) => i += 1,
            _ => break,
        }
        if tokens.get(i).map(|(token, _)| token) == Some(&Token::PathSep) {
            i += 1;
        } else {
            break;
        }
    }
    out.push(prefix);
    i
}

/// The path from the crate root that `path`, named in module `module` inside `inline`
/// inline modules, stands for (`None` for a `super` above the root). `magic_rays::` is the
/// library, whose modules have the same names in this graph as `crate::` in it.
fn resolve(path: &[String], module: &[String], inline: usize) -> Option<Vec<String>> {
    let (first, rest) = path.split_first()?;
    match first.as_str() {
        "crate" | "magic_rays" => Some(rest.to_vec()),
        "self" => Some(module.iter().chain(rest).cloned().collect()),
        "super" => {
            let supers = path
                .iter()
                .take_while(|segment| *segment == "super")
                .count();
            let levels_up = supers.saturating_sub(inline);
            let mut absolute = module[..module.len().checked_sub(levels_up)?].to_vec();
            absolute.extend(path[supers..].iter().cloned());
            Some(absolute)
        }
        _ => Some(module.iter().chain(path).cloned().collect()),
    }
}

/// The longest module among `modules` that `path` starts with ("" for the crate root).
fn longest_module(path: &[String], modules: &BTreeSet<String>) -> String {
    (0..=path.len())
        .rev()
        .map(|length| path[..length].join("::"))
        .find(|prefix| modules.contains(prefix))
        .unwrap_or_default()
}

/// Every circle of `graph`, one line for each strongly connected component of more than one
/// module: its modules, and the shortest circle through the first, with where each step is
/// named.
fn circles(graph: &Graph) -> Vec<String> {
    strongly_connected(graph)
        .into_iter()
        .filter(|component| component.len() > 1)
        .map(|component| {
            let start = component.iter().next().unwrap();
            let steps: Vec<String> = shortest_circle(graph, start, &component)
                .windows(2)
                .map(|step| {
                    let (file, line) = &graph[&step[0]][&step[1]];
                    format!("{} -> {} ({file}:{line})", step[0], step[1])
                })
                .collect();
            let members: Vec<&str> = component.iter().map(String::as_str).collect();
            format!("{{{}}}: {}", members.join(", "), steps.join(", "))
        })
        .collect()
}

/// The strongly connected components of `graph` (Tarjan's algorithm).
fn strongly_connected(graph: &Graph) -> Vec<BTreeSet<String>> {
    struct Search<'a> {
        graph: &'a Graph,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        components: Vec<BTreeSet<String>>,
    }
    impl<'a> Search<'a> {
        fn visit(&mut self, node: &'a str) {
            let number = self.index.len();
            self.index.insert(node, number);
            self.low.insert(node, number);
            self.stack.push(node);
            for next in self.graph[node].keys() {
                let next = next.as_str();
                if !self.graph.contains_key(next) {
                    continue;
                }
                if !self.index.contains_key(next) {
                    self.visit(next);
                    self.low.insert(node, self.low[node].min(self.low[next]));
                } else if self.stack.contains(&next) {
                    self.low.insert(node, self.low[node].min(self.index[next]));
                }
            }
            if self.low[node] == self.index[node] {
                let mut component = BTreeSet::new();
                while let Some(member) = self.stack.pop() {
                    component.insert(member.to_string());
                    if member == node {
                        break;
                    }
                }
                self.components.push(component);
            }
        }
    }
    let mut search = Search {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        components: Vec::new(),
    };
    for node in graph.keys() {
        if !search.index.contains_key(node.as_str()) {
            search.visit(node);
        }
    }
    search.components
}

/// The shortest path from `start` back to itself inside `component` (breadth first), as the
/// modules in order, `start` at both ends.
fn shortest_circle(graph: &Graph, start: &str, component: &BTreeSet<String>) -> Vec<String> {
    let mut came_from: BTreeMap<&str, &str> = BTreeMap::new();
    let mut queue = VecDeque::from([start]);
    while let Some(node) = queue.pop_front() {
        for next in graph[node].keys().filter(|next| component.contains(*next)) {
            if next == start {
                let mut path = vec![start.to_string(), node.to_string()];
                let mut at = node;
                while let Some(previous) = came_from.get(at) {
                    path.push(previous.to_string());
                    at = previous;
                }
                path.reverse();
                return path;
            }
            if next != start && !came_from.contains_key(next.as_str()) {
                came_from.insert(next, node);
                queue.push_back(next);
            }
        }
    }
    unreachable!("a strongly connected component has a circle through each member")
}
