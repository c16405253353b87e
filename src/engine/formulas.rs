//! Plugin formulas (docs/CONTRACT.md §6): named evalexpr expressions in floating point, evaluated in
//! dependency order like spreadsheet cells.
//!
//! Dialect: evalexpr 11 with every integer literal read as a float (`1/2` = 0.5), `^` for
//! powers (`-2^2` = −4, unlike Excel's 4), `&&`, `||`, `!`, comparisons, `if(c, a, b)`, and the
//! functions of [`super::functions::Func`]. Assignment and `;` are rejected.

use super::functions::Func;
use super::{Quantities, Scalar};
use evalexpr::{
    build_operator_tree, ContextWithMutableFunctions, ContextWithMutableVariables, EvalexprError,
    HashMapContext, Node, Operator, Value,
};
use std::collections::{HashMap, HashSet};

/// One parsed formula.
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    /// Name (a new quantity).
    pub name: String,
    /// Expression as entered.
    pub expression: String,
    /// Unit (for people).
    pub unit: String,
    /// Description.
    pub description: String,
    /// Its position in the list it was parsed from (for locating messages).
    pub index: usize,
    tree: Node,
    deps: Vec<String>,
}

/// One formula as written: name, expression, unit and description (a row of a formula table,
/// or an entry of a JSON document).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Source {
    /// Name (a new quantity).
    pub name: String,
    /// Expression.
    pub expression: String,
    /// Unit (for people).
    pub unit: String,
    /// Description.
    pub description: String,
}

/// Which part of a formula a problem is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The name.
    Name,
    /// The expression.
    Expression,
}

/// A problem with one formula: which (its index in the source list), which part, and what.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct FormulaError {
    /// Index of the formula in the list given to [`FormulaSet::parse`].
    pub index: usize,
    /// The formula's name.
    pub name: String,
    /// The part the problem is in.
    pub part: Part,
    /// What is wrong, in words.
    pub message: String,
}

impl FormulaError {
    fn new(index: usize, name: &str, part: Part, message: String) -> Self {
        Self {
            index,
            name: name.to_string(),
            part,
            message,
        }
    }
}

impl Formula {
    /// The names this formula uses (variables and other formulas).
    pub fn deps(&self) -> &[String] {
        &self.deps
    }
}

/// The seakeep functions in a context built once and shared (also across threads) by
/// repeated evaluations ([`FormulaSet::evaluate_target`]).
pub struct Functions(HashMapContext);

impl Functions {
    /// The context with every function of [`super::functions::Func`].
    pub fn new() -> Self {
        Self(context())
    }
}

impl Default for Functions {
    fn default() -> Self {
        Self::new()
    }
}

/// A context of a few variables on top of the shared functions.
struct Layered<'a> {
    functions: &'a HashMapContext,
    vars: &'a [(&'a str, Value)],
}

impl evalexpr::Context for Layered<'_> {
    fn get_value(&self, identifier: &str) -> Option<&Value> {
        self.vars
            .iter()
            .find(|(n, _)| *n == identifier)
            .map(|(_, v)| v)
    }
    fn call_function(&self, identifier: &str, argument: &Value) -> evalexpr::EvalexprResult<Value> {
        self.functions.call_function(identifier, argument)
    }
    fn are_builtin_functions_disabled(&self) -> bool {
        self.functions.are_builtin_functions_disabled()
    }
    fn set_builtin_functions_disabled(&mut self, _: bool) -> evalexpr::EvalexprResult<()> {
        Err(EvalexprError::ContextNotMutable)
    }
}

/// A set of formulas in evaluation order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FormulaSet {
    formulas: Vec<Formula>,
}

fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    c.next().is_some_and(|f| f.is_ascii_lowercase() || f == '_')
        && c.all(|x| x.is_ascii_lowercase() || x.is_ascii_digit() || x == '_')
}

/// The up to three known names closest to `name`.
pub fn closest<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut scored: Vec<(usize, &str)> = known
        .into_iter()
        .map(|k| {
            let d = strsim::levenshtein(name, k);
            let d = if k.contains(name) || name.contains(k) {
                d.min(2)
            } else {
                d
            };
            (d, k)
        })
        .filter(|(d, k)| *d <= (name.len().max(k.len()) / 3).max(2))
        .collect();
    scored.sort();
    scored
        .into_iter()
        .take(3)
        .map(|(_, k)| k.to_string())
        .collect()
}

/// Reads integer literals as floats and rejects assignment and chaining.
fn normalise(node: &mut Node) -> Result<(), String> {
    match node.operator() {
        Operator::Assign
        | Operator::AddAssign
        | Operator::SubAssign
        | Operator::MulAssign
        | Operator::DivAssign
        | Operator::ModAssign
        | Operator::ExpAssign
        | Operator::AndAssign
        | Operator::OrAssign => return Err("assignment is not allowed in a formula".into()),
        Operator::Chain => return Err("';' is not allowed in a formula".into()),
        Operator::Const {
            value: Value::Int(i),
        } => {
            let f = *i as f64;
            *node.operator_mut() = Operator::Const {
                value: Value::Float(f),
            };
        }
        Operator::Const {
            value: Value::String(_),
        } => return Err("text values are not allowed in a formula".into()),
        _ => {}
    }
    for child in node.children_mut() {
        normalise(child)?;
    }
    Ok(())
}

fn function_names() -> HashSet<&'static str> {
    Func::ALL.into_iter().map(Func::name).collect()
}

/// What a formula may refer to while the set is parsed.
struct Scope<'a> {
    known: &'a [String],
    known_set: HashSet<&'a str>,
    names: Vec<&'a str>,
    names_set: HashSet<&'a str>,
    functions: HashSet<&'static str>,
}

/// "; did you mean …?" for close names, or nothing.
pub fn did_you_mean(near: &[String]) -> String {
    if near.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", near.join(", "))
    }
}

/// The number of arguments of a function call from its argument node: `f()` 0, `f(a)` 1,
/// `f(a, b)` 2 (parentheses around an argument do not count).
fn argument_count(node: &Node) -> usize {
    match (node.operator(), node.children()) {
        (Operator::RootNode, []) => 0,
        (Operator::RootNode, [c]) => argument_count(c),
        (Operator::Tuple, c) => c.len(),
        _ => 1,
    }
}

/// A problem, in plain words, for every call with the wrong number of arguments.
fn arity_problems(tree: &Node) -> Vec<String> {
    let words = |n: usize| if n == 1 { "argument" } else { "arguments" };
    tree.iter()
        .filter_map(|node| {
            let Operator::FunctionIdentifier { identifier } = node.operator() else {
                return None;
            };
            let (lo, hi) = Func::named(identifier)?.arity();
            let n = node.children().first().map_or(0, argument_count);
            if (lo..=hi).contains(&n) {
                return None;
            }
            Some(match (lo, hi) {
                (0, 0) => format!("{identifier} takes no argument, found {n}"),
                (lo, usize::MAX) => {
                    format!("{identifier} takes at least {lo} {}, found {n}", words(lo))
                }
                (lo, _) => format!("{identifier} takes {lo} {}, found {n}", words(lo)),
            })
        })
        .collect()
}

/// A value as the user wrote it: `true`, `2.5`, `"text"`.
fn shown(v: &Value) -> String {
    match v {
        Value::Boolean(b) => format!("the boolean {b}"),
        Value::Float(x) => format!("the number {x}"),
        Value::Int(i) => format!("the number {i}"),
        Value::String(t) => format!("the text \"{t}\""),
        Value::Tuple(_) => "a list of values".into(),
        Value::Empty => "nothing".into(),
    }
}

/// An evaluation error in the words of a formula's author, not of evalexpr's types.
///
/// # Examples
///
/// ```
/// use seakeep::engine::formulas::plain;
///
/// let e = evalexpr::EvalexprError::ExpectedNumber { actual: evalexpr::Value::Boolean(true) };
/// assert_eq!(plain(&e), "a number was expected, found the boolean true");
/// ```
pub fn plain(e: &EvalexprError) -> String {
    match e {
        EvalexprError::ExpectedNumber { actual }
        | EvalexprError::ExpectedFloat { actual }
        | EvalexprError::ExpectedInt { actual }
        | EvalexprError::ExpectedNumberOrString { actual } => {
            format!("a number was expected, found {}", shown(actual))
        }
        EvalexprError::ExpectedBoolean { actual } => {
            format!(
                "a boolean (true or false) was expected, found {}",
                shown(actual)
            )
        }
        EvalexprError::TypeError { actual, .. } => {
            format!("{} cannot be used here", shown(actual))
        }
        EvalexprError::DivisionError { .. } => "a division by zero".into(),
        other => other.to_string(),
    }
}

/// The value of formula `name` as a scalar: a finite number or a boolean, else the problem
/// in words.
fn scalar_of(name: &str, result: Result<Value, EvalexprError>) -> Result<Scalar, String> {
    match result {
        Ok(Value::Float(x)) if x.is_finite() => Ok(Scalar::Number(x)),
        Ok(Value::Int(i)) => Ok(Scalar::Number(i as f64)),
        Ok(Value::Boolean(b)) => Ok(Scalar::Bool(b)),
        Ok(Value::Float(x)) => Err(format!("formula '{name}' gives the non-finite value {x}")),
        Ok(v) => Err(format!(
            "formula '{name}' must give a number or a boolean, gives {v}"
        )),
        Err(e) => Err(format!(
            "formula '{name}' cannot be evaluated: {}",
            plain(&e)
        )),
    }
}

/// The longest expression accepted: Excel's limit for the text of a cell.
pub const MAX_EXPRESSION_CHARS: usize = 32_767;
/// The deepest nesting of parentheses accepted (the parser recurses once per level).
pub const MAX_NESTING: usize = 100;
/// The longest run of prefix operators (`- - - x`, `!!x`) accepted.
pub const MAX_PREFIX_RUN: usize = 16;

/// The most plugin formulas a workbook may hold: far more than any design study uses (a few
/// hundred), few enough that their trees, results and echo stay within the memory budget.
pub const MAX_FORMULAS: usize = 50_000;
/// The most characters all expressions together may hold. A parsed expression costs about
/// 125 bytes a character at worst (`1+1+…`): two million characters stay near 250 MB, where
/// a thousand expressions at Excel's cell limit would take 4 GB.
pub const MAX_FORMULA_TEXT: usize = 2_000_000;

/// The formulas against their count and their total text, before any is parsed: the error
/// at the first formula past a limit.
fn check_set_limits(rows: &[Source]) -> Result<(), FormulaError> {
    if rows.len() > MAX_FORMULAS {
        let r = &rows[MAX_FORMULAS];
        return Err(FormulaError::new(
            MAX_FORMULAS,
            &r.name,
            Part::Name,
            format!(
                "{} plugin formulas; at most {MAX_FORMULAS} are evaluated (this is formula {})",
                rows.len(),
                MAX_FORMULAS + 1
            ),
        ));
    }
    let mut total = 0usize;
    for (index, r) in rows.iter().enumerate() {
        total += r.expression.chars().count();
        if total > MAX_FORMULA_TEXT {
            return Err(FormulaError::new(
                index,
                &r.name,
                Part::Expression,
                format!(
                    "formula '{}': the expressions up to this one hold {total} characters; at most {MAX_FORMULA_TEXT} are accepted in all",
                    r.name
                ),
            ));
        }
    }
    Ok(())
}

/// Checks an expression against the limits before it is parsed, so that no input can make
/// the recursive parser overflow its stack or take super-linear time.
///
/// # Errors
/// The limit exceeded, in words.
pub fn check_limits(expression: &str) -> Result<(), String> {
    let n = expression.chars().count();
    if n > MAX_EXPRESSION_CHARS {
        return Err(format!(
            "the expression has {n} characters; at most {MAX_EXPRESSION_CHARS} are accepted (Excel's limit for a cell)"
        ));
    }
    let (mut depth, mut deepest, mut run, mut longest) = (0usize, 0usize, 0usize, 0usize);
    let mut prev_operand = false;
    for c in expression.chars() {
        match c {
            '(' => {
                depth += 1;
                deepest = deepest.max(depth);
                prev_operand = false;
                run = 0;
            }
            ')' => {
                depth = depth.saturating_sub(1);
                prev_operand = true;
            }
            '-' | '+' | '!' if !prev_operand => {
                run += 1;
                longest = longest.max(run);
            }
            c if c.is_whitespace() => {}
            c => {
                prev_operand = c.is_alphanumeric() || c == '_' || c == '.';
                run = 0;
            }
        }
    }
    if deepest > MAX_NESTING {
        return Err(format!(
            "parentheses are nested {deepest} deep; at most {MAX_NESTING} levels are accepted"
        ));
    }
    if longest > MAX_PREFIX_RUN {
        return Err(format!(
            "{longest} prefix operators in a row; at most {MAX_PREFIX_RUN} are accepted"
        ));
    }
    Ok(())
}

impl Scope<'_> {
    /// Parses one formula's expression and checks its names and functions.
    fn expression(&self, index: usize, r: &Source) -> Result<Formula, Vec<FormulaError>> {
        let at = |msg: String| FormulaError::new(index, &r.name, Part::Expression, msg);
        check_limits(&r.expression).map_err(|m| vec![at(format!("formula '{}': {m}", r.name))])?;
        let mut tree = build_operator_tree(&r.expression).map_err(|e| {
            vec![at(format!(
                "formula '{}': cannot parse '{}': {e}",
                r.name, r.expression
            ))]
        })?;
        normalise(&mut tree).map_err(|e| vec![at(format!("formula '{}': {e}", r.name))])?;
        let mut problems = Vec::new();
        let mut deps: Vec<String> = Vec::new();
        for v in tree.iter_variable_identifiers() {
            if !self.known_set.contains(v) && !self.names_set.contains(v) {
                let all = self.known.iter().map(String::as_str);
                let near = closest(v, all.chain(self.names.iter().copied()));
                problems.push(at(format!(
                    "formula '{}' uses the unknown name '{v}'{}",
                    r.name,
                    did_you_mean(&near)
                )));
            } else if !deps.iter().any(|d| d == v) {
                deps.push(v.to_string());
            }
        }
        problems.extend(
            arity_problems(&tree)
                .into_iter()
                .map(|m| at(format!("formula '{}': {m}", r.name))),
        );
        for f in tree.iter_function_identifiers() {
            if !self.functions.contains(f) {
                let near = closest(f, self.functions.iter().copied());
                problems.push(at(format!(
                    "formula '{}' calls the unknown function '{f}'{}",
                    r.name,
                    did_you_mean(&near)
                )));
            }
        }
        if !problems.is_empty() {
            return Err(problems);
        }
        Ok(Formula {
            name: r.name.clone(),
            expression: r.expression.clone(),
            unit: r.unit.clone(),
            description: r.description.clone(),
            index,
            tree,
            deps,
        })
    }
}

impl FormulaSet {
    /// Parses formulas. `known` holds every variable the caller provides (for a workbook
    /// kind: its scalar input keys and result keys).
    ///
    /// # Errors
    /// Every problem found, each naming the formula's index: bad or duplicate names, names
    /// equal to a key, syntax errors, assignment, unknown variables or functions (with the
    /// closest known names), cycles; more than [`MAX_FORMULAS`] formulas or
    /// [`MAX_FORMULA_TEXT`] characters of expressions (checked before any is parsed).
    pub fn parse(rows: &[Source], known: &[String]) -> Result<Self, Vec<FormulaError>> {
        check_set_limits(rows).map_err(|e| vec![e])?;
        let mut problems = Vec::new();
        let scope = Scope {
            known,
            known_set: known.iter().map(String::as_str).collect(),
            names: rows.iter().map(|r| r.name.as_str()).collect(),
            names_set: rows.iter().map(|r| r.name.as_str()).collect(),
            functions: function_names(),
        };
        let mut seen: HashMap<&str, usize> = HashMap::new();
        let mut parsed = Vec::new();
        for (index, r) in rows.iter().enumerate() {
            let name_problem = |msg: String| FormulaError::new(index, &r.name, Part::Name, msg);
            if !is_identifier(&r.name) {
                problems.push(name_problem(format!(
                    "formula name '{}' must be snake_case (a–z, 0–9, _)",
                    r.name
                )));
                continue;
            }
            if let Some(first) = seen.insert(r.name.as_str(), index) {
                problems.push(name_problem(format!(
                    "formula '{}' is defined twice (also as formula {})",
                    r.name,
                    first + 1
                )));
                continue;
            }
            if scope.known_set.contains(r.name.as_str()) {
                problems.push(name_problem(format!(
                    "formula name '{}' is already an input or result key",
                    r.name
                )));
                continue;
            }
            match scope.expression(index, r) {
                Ok(f) => parsed.push(f),
                Err(e) => problems.extend(e),
            }
        }
        if !problems.is_empty() {
            return Err(problems);
        }
        order(parsed).map(|formulas| Self { formulas })
    }

    /// The formulas for which `keep` is true, in the same order (a formula kept must not use
    /// one left out, or its evaluation reports the name as not available).
    pub fn subset(&self, keep: impl Fn(&Formula) -> bool) -> Self {
        Self {
            formulas: self.formulas.iter().filter(|f| keep(f)).cloned().collect(),
        }
    }

    /// The indices (evaluation order) of `target` and every formula it uses, directly or
    /// through others; empty when `target` is not a formula.
    pub fn closure(&self, target: &str) -> Vec<usize> {
        let by_name: HashMap<&str, usize> = self
            .formulas
            .iter()
            .enumerate()
            .map(|(i, f)| (f.name.as_str(), i))
            .collect();
        let mut need = vec![false; self.formulas.len()];
        let mut stack = vec![target];
        while let Some(n) = stack.pop() {
            if let Some(&i) = by_name.get(n) {
                if !need[i] {
                    need[i] = true;
                    stack.extend(self.formulas[i].deps.iter().map(String::as_str));
                }
            }
        }
        (0..self.formulas.len()).filter(|i| need[*i]).collect()
    }

    /// Evaluates the formulas `closure` (from [`FormulaSet::closure`]; the last is the
    /// target) with the other names taken from `lookup`, and returns the target's value.
    ///
    /// # Errors
    /// A name that `lookup` does not give, an evaluation error, or a non-finite or
    /// non-scalar value, as a message naming the formula.
    pub fn evaluate_target(
        &self,
        closure: &[usize],
        functions: &Functions,
        lookup: &dyn Fn(&str) -> Option<Scalar>,
    ) -> Result<Scalar, String> {
        let mut done: HashMap<&str, Scalar> = HashMap::with_capacity(closure.len());
        let mut last = None;
        let mut vars: Vec<(&str, Value)> = Vec::new();
        for &i in closure {
            let Some(f) = self.formulas.get(i) else {
                return Err(format!("formula index {i} out of range"));
            };
            vars.clear();
            for d in &f.deps {
                let v = done
                    .get(d.as_str())
                    .copied()
                    .or_else(|| lookup(d))
                    .ok_or_else(|| format!("formula '{}': '{d}' is not available here", f.name))?;
                vars.push((
                    d.as_str(),
                    match v {
                        Scalar::Number(x) => Value::Float(x),
                        Scalar::Bool(b) => Value::Boolean(b),
                    },
                ));
            }
            let ctx = Layered {
                functions: &functions.0,
                vars: &vars,
            };
            let v = scalar_of(&f.name, f.tree.eval_with_context(&ctx))?;
            done.insert(f.name.as_str(), v);
            last = Some(v);
        }
        last.ok_or_else(|| "no formula to evaluate".to_string())
    }

    /// Formulas in evaluation order.
    pub fn formulas(&self) -> &[Formula] {
        &self.formulas
    }
    /// True when there are no formulas.
    pub fn is_empty(&self) -> bool {
        self.formulas.is_empty()
    }

    /// Evaluates every formula with `vars` as variables and returns the values in
    /// evaluation order.
    ///
    /// # Errors
    /// A formula that uses a quantity not available in this case, fails to evaluate, or
    /// gives a non-finite or non-scalar value.
    pub fn evaluate(&self, vars: &Quantities) -> Result<Vec<(String, Scalar)>, Vec<FormulaError>> {
        let mut ctx = context();
        let mut out: Vec<(String, Scalar)> = Vec::new();
        // the values so far by name (a lookup per dependency, not a scan of `out`)
        let mut value_of: HashMap<&str, Scalar> = HashMap::new();
        let mut problems = Vec::new();
        let mut failed: HashSet<&str> = HashSet::new();
        for f in &self.formulas {
            let at = |msg: String| FormulaError::new(f.index, &f.name, Part::Expression, msg);
            let mut ok = true;
            for d in &f.deps {
                if failed.contains(d.as_str()) {
                    ok = false;
                    continue;
                }
                let value = vars
                    .get(d)
                    .or_else(|| value_of.get(d.as_str()).map(|v| Some(*v)));
                match value {
                    Some(Some(Scalar::Number(x))) => set(&mut ctx, d, Value::Float(x)),
                    Some(Some(Scalar::Bool(b))) => set(&mut ctx, d, Value::Boolean(b)),
                    _ => {
                        problems.push(at(format!(
                            "formula '{}': '{d}' is not available in this case",
                            f.name
                        )));
                        ok = false;
                    }
                }
            }
            if !ok {
                failed.insert(&f.name);
                continue;
            }
            match scalar_of(&f.name, f.tree.eval_with_context(&ctx)) {
                Ok(v) => {
                    value_of.insert(f.name.as_str(), v);
                    out.push((f.name.clone(), v));
                }
                Err(message) => {
                    problems.push(at(message));
                    failed.insert(&f.name);
                }
            }
        }
        if problems.is_empty() {
            Ok(out)
        } else {
            Err(problems)
        }
    }
}

fn set(ctx: &mut HashMapContext, name: &str, v: Value) {
    // Setting a variable cannot fail for a fresh name or one of the same type; a type
    // change (number ↔ boolean) is not possible because each name has one source.
    let _ = ctx.set_value(name.to_string(), v);
}

/// A cycle among the formulas not `done` by the ordering: a walk from the first of them
/// along their remaining dependencies (`idx`: a name's formula) until a formula repeats, from
/// that formula on.
fn cycle_path(
    formulas: &[Formula],
    done: &[usize],
    idx: &dyn Fn(&str) -> Option<usize>,
) -> Vec<usize> {
    let n = formulas.len();
    // Walk from a remaining formula along remaining dependencies until a name repeats.
    let mut left = vec![true; n];
    for &i in done {
        left[i] = false;
    }
    // some formula is left: fewer were done than there are
    let first_left = left.iter().position(|l| *l).unwrap_or(0);
    let mut on_path = vec![false; n];
    let mut path: Vec<usize> = vec![first_left];
    on_path[first_left] = true;
    loop {
        let cur = path[path.len() - 1];
        let Some(next) = formulas[cur]
            .deps
            .iter()
            .filter_map(|d| idx(d))
            .find(|j| left[*j])
        else {
            break;
        };
        if on_path[next] {
            if let Some(p) = path.iter().position(|x| *x == next) {
                path.drain(..p);
            }
            break;
        }
        on_path[next] = true;
        path.push(next);
    }
    path
}

/// Orders formulas so that each comes after the formulas it uses (Kahn's algorithm); a
/// cycle is an error naming the formulas on it.
fn order(formulas: Vec<Formula>) -> Result<Vec<Formula>, Vec<FormulaError>> {
    let names: Vec<String> = formulas.iter().map(|f| f.name.clone()).collect();
    let by_name: HashMap<&str, usize> = names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.as_str(), i))
        .collect();
    let idx = |n: &str| by_name.get(n).copied();
    let n = formulas.len();
    let mut indegree = vec![0usize; n];
    let mut users: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, f) in formulas.iter().enumerate() {
        for d in &f.deps {
            if let Some(j) = idx(d) {
                indegree[i] += 1;
                users[j].push(i);
            }
        }
    }
    // Stable: among ready formulas keep the sheet order (the smallest index first).
    let mut ready: std::collections::BinaryHeap<std::cmp::Reverse<usize>> = (0..n)
        .filter(|i| indegree[*i] == 0)
        .map(std::cmp::Reverse)
        .collect();
    let mut done = Vec::new();
    while let Some(std::cmp::Reverse(i)) = ready.pop() {
        done.push(i);
        for &u in &users[i] {
            indegree[u] -= 1;
            if indegree[u] == 0 {
                ready.push(std::cmp::Reverse(u));
            }
        }
    }
    if done.len() < n {
        let path = cycle_path(&formulas, &done, &idx);
        let cycle: Vec<&str> = path.iter().map(|i| names[*i].as_str()).collect();
        let first = &formulas[path[0]];
        let msg = format!(
            "formulas form a cycle: {} → {}",
            cycle.join(" → "),
            cycle[0]
        );
        return Err(vec![FormulaError::new(
            first.index,
            &first.name,
            Part::Expression,
            msg,
        )]);
    }
    let mut slots: Vec<Option<Formula>> = formulas.into_iter().map(Some).collect();
    Ok(done.into_iter().filter_map(|i| slots[i].take()).collect())
}

/// A context with the seakeep functions ([`Func`]).
fn context() -> HashMapContext {
    let mut ctx = HashMapContext::new();
    for f in Func::ALL {
        if let Some(function) = f.function() {
            let _ = ctx.set_function(f.name().to_string(), function);
        }
    }
    ctx
}

#[cfg(test)]
#[path = "tests/formulas.rs"]
mod tests;
