use super::*;

fn rows(list: &[(&str, &str)]) -> Vec<Source> {
    list.iter()
        .map(|(n, e)| Source {
            name: n.to_string(),
            expression: e.to_string(),
            unit: String::new(),
            description: String::new(),
        })
        .collect()
}

fn vars() -> (Vec<String>, Quantities) {
    let mut q = Quantities::new();
    q.number("roll_max_deg", Some(12.5));
    q.number("msi_pct", Some(4.0));
    q.number("acc_vertical_rms_g", Some(0.03));
    q.set("active_stabilisation", Some(Scalar::Bool(false)));
    q.number("heave_max_m", None);
    let names = q.iter().map(|e| e.0.clone()).collect();
    (names, q)
}

fn eval(list: &[(&str, &str)]) -> Result<Vec<(String, Scalar)>, Vec<FormulaError>> {
    let (names, q) = vars();
    FormulaSet::parse(&rows(list), &names)?.evaluate(&q)
}

#[test]
fn float_arithmetic() {
    let r = eval(&[
        ("half", "1/2"),
        ("p", "-2^2"),
        ("m", "7 % 4"),
        ("f", "max(1, 3, 2) + min(4, 5)"),
    ])
    .unwrap();
    assert_eq!(r[0], ("half".into(), Scalar::Number(0.5)));
    assert_eq!(r[1].1, Scalar::Number(-4.0));
    assert_eq!(r[2].1, Scalar::Number(3.0));
    assert_eq!(r[3].1, Scalar::Number(7.0));
}

#[test]
fn functions() {
    let list = [
        ("a", "sqrt(16) + ln(exp(2)) + log10(1000)"),
        ("b", "deg(rad(30))"),
        ("c", "norm_cdf(0)"),
        ("d", "erf(0.5)"),
        ("e", "atan2(1, 1) * 4 - pi()"),
        ("f", "if(roll_max_deg > 10, 1, 0)"),
    ];
    let r = eval(&list).unwrap();
    assert_eq!(r[0].1, Scalar::Number(9.0));
    assert!((r[1].1.number().unwrap() - 30.0).abs() < 1e-12);
    assert_eq!(r[2].1, Scalar::Number(0.5));
    assert!(
        (r[3].1.number().unwrap() - 0.520_499_877_813_046_5).abs() < 1e-9,
        "{:?}",
        r[3]
    );
    assert!(r[4].1.number().unwrap().abs() < 1e-15);
    assert_eq!(r[5].1, Scalar::Number(1.0));
}

#[test]
fn dependency_order_is_independent_of_row_order() {
    let a = eval(&[("c", "b * 2"), ("b", "a + 1"), ("a", "roll_max_deg")]).unwrap();
    let b = eval(&[("a", "roll_max_deg"), ("b", "a + 1"), ("c", "b * 2")]).unwrap();
    let get = |r: &Vec<(String, Scalar)>, n: &str| r.iter().find(|x| x.0 == n).map(|x| x.1);
    for n in ["a", "b", "c"] {
        assert_eq!(get(&a, n), get(&b, n));
    }
    assert_eq!(get(&a, "c"), Some(Scalar::Number(27.0)));
    assert_eq!(a[0].0, "a");
}

#[test]
fn booleans() {
    let list = [
        ("comfort_ok", "msi_pct < 10 && acc_vertical_rms_g < 0.05"),
        ("stab", "!active_stabilisation"),
        ("margin_deg", "25.0 - roll_max_deg"),
    ];
    let r = eval(&list).unwrap();
    assert_eq!(r[0].1, Scalar::Bool(true));
    assert_eq!(r[1].1, Scalar::Bool(true));
    assert_eq!(r[2].1, Scalar::Number(12.5));
}

#[test]
fn cycle_is_named() {
    let e = eval(&[
        ("x", "roll_max_deg"),
        ("a", "c + 1"),
        ("b", "a + 1"),
        ("c", "b + x"),
    ])
    .unwrap_err();
    assert_eq!(e.len(), 1);
    let m = &e[0].message;
    assert!(
        m.contains("cycle") && m.contains('a') && m.contains('b') && m.contains('c'),
        "{m}"
    );
    assert!(!m.contains("x →"), "{m}");
    assert!(eval(&[("a", "a + 1")]).unwrap_err()[0]
        .message
        .contains("a → a"));
}

#[test]
fn unknown_names_suggest_close_ones() {
    let e = eval(&[("m", "roll_mx_deg * 2")]).unwrap_err();
    assert!(
        e[0].message.contains("'roll_mx_deg'") && e[0].message.contains("roll_max_deg"),
        "{}",
        e[0].message
    );
    assert_eq!((e[0].index, e[0].part), (0, Part::Expression));
    let e = eval(&[("m", "sqr(4)")]).unwrap_err();
    assert!(e[0].message.contains("sqrt"), "{}", e[0].message);
}

#[test]
fn rejected_forms() {
    for (n, ex) in [
        ("a", "b = 2"),
        ("a", "1; 2"),
        ("a", "\"text\""),
        ("a", "1 +"),
        ("roll_max_deg", "1"),
        ("Bad", "1"),
    ] {
        assert!(eval(&[(n, ex)]).is_err(), "{ex}");
    }
    assert!(eval(&[("a", "1"), ("a", "2")]).unwrap_err()[0]
        .message
        .contains("twice"));
    assert!(eval(&[("a", "1/0")]).unwrap_err()[0]
        .message
        .contains("non-finite"));
    assert!(eval(&[("a", "heave_max_m * 2")]).unwrap_err()[0]
        .message
        .contains("not available"));
}

#[test]
fn hostile_expressions_are_refused_before_parsing_never_crash() {
    let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
    let minus = format!("{}1", "-".repeat(20_000));
    let spaced = format!("{}1", "- ".repeat(6_000));
    let long = format!("1{}", " + 1".repeat(10_000));
    let bang = format!("{}true", "!".repeat(100));
    for (e, want) in [
        (&deep, "nested 10000 deep"),
        (&minus, "20000 prefix operators"),
        (&spaced, "6000 prefix operators"),
        (&long, "at most 32767"),
        (&bang, "100 prefix operators"),
    ] {
        let err = eval(&[("x", e.as_str())]).unwrap_err();
        assert!(err[0].message.contains(want), "{}", err[0].message);
    }
    // at the limits they still parse
    let ok = format!("{}1{}", "(".repeat(MAX_NESTING), ")".repeat(MAX_NESTING));
    assert!(eval(&[("x", ok.as_str())]).is_ok());
    assert_eq!(eval(&[("x", "-(-(2))")]).unwrap()[0].1, Scalar::Number(2.0));
    assert_eq!(eval(&[("x", "2 - -3")]).unwrap()[0].1, Scalar::Number(5.0));
}

#[test]
fn functions_check_their_argument_count_in_plain_words() {
    for (e, want) in [
        ("pi(1, 2, 3)", "pi takes no argument, found 3"),
        ("sqrt(1, 2)", "sqrt takes 1 argument, found 2"),
        ("atan2(1)", "atan2 takes 2 arguments, found 1"),
        ("if(true, 1)", "if takes 3 arguments, found 2"),
        ("max()", "max takes at least 1 argument, found 0"),
    ] {
        let err = eval(&[("x", e)]).unwrap_err();
        assert!(err[0].message.contains(want), "{e}: {}", err[0].message);
    }
    for e in [
        "pi()",
        "sqrt((4))",
        "atan2((1), 2)",
        "max(1, 2, 3)",
        "if(true, 1, 2)",
    ] {
        assert!(eval(&[("x", e)]).is_ok(), "{e}");
    }
}

#[test]
fn the_count_and_the_text_of_all_formulas_are_bounded_before_any_is_parsed() {
    let (names, _) = vars();
    let many: Vec<(String, String)> = (0..=MAX_FORMULAS)
        .map(|i| (format!("f{i}"), "1".to_string()))
        .collect();
    let list: Vec<(&str, &str)> = many.iter().map(|(n, e)| (n.as_str(), e.as_str())).collect();
    assert!(FormulaSet::parse(&rows(&list[..MAX_FORMULAS]), &names).is_ok());
    let e = FormulaSet::parse(&rows(&list), &names).expect_err("one formula over");
    assert_eq!(e.len(), 1);
    assert_eq!(e[0].index, MAX_FORMULAS);
    assert!(
        e[0].message.contains("at most 50000 are evaluated"),
        "{}",
        e[0].message
    );
    // expressions within Excel's cell limit each, over the total together: refused at the
    // formula that passes it (this one would not even parse: nothing is parsed first)
    let long = "1+".repeat(MAX_EXPRESSION_CHARS / 2);
    let n = MAX_FORMULA_TEXT / long.len() + 1;
    let big: Vec<(String, String)> = (0..n).map(|i| (format!("g{i}"), long.clone())).collect();
    let list: Vec<(&str, &str)> = big.iter().map(|(n, e)| (n.as_str(), e.as_str())).collect();
    let e = FormulaSet::parse(&rows(&list), &names).expect_err("over the text");
    assert_eq!(e.len(), 1);
    assert_eq!(e[0].index, n - 1);
    assert!(
        e[0].message.contains("at most 2000000 are accepted in all"),
        "{}",
        e[0].message
    );
}

#[test]
fn a_long_chain_of_formulas_evaluates_in_order_to_its_value() {
    // 20 000 formulas, each using the one before: the values and their order (the lookups
    // by name are indexed; docs/PERFORMANCE.md measures the time)
    let (names, q) = vars();
    let chain: Vec<(String, String)> = (0..20_000)
        .map(|i| {
            let e = if i == 0 {
                "msi_pct".to_string()
            } else {
                format!("c{} + 1", i - 1)
            };
            (format!("c{i}"), e)
        })
        .rev()
        .collect();
    let list: Vec<(&str, &str)> = chain
        .iter()
        .map(|(n, e)| (n.as_str(), e.as_str()))
        .collect();
    let set = FormulaSet::parse(&rows(&list), &names).expect("parses");
    let out = set.evaluate(&q).expect("evaluates");
    assert_eq!(out.len(), 20_000);
    assert_eq!(out[0].0, "c0");
    assert_eq!(
        out[19_999],
        ("c19999".to_string(), Scalar::Number(4.0 + 19_999.0))
    );
    let closure = set.closure("c19999");
    assert_eq!(closure.len(), 20_000);
    let v = set
        .evaluate_target(&closure, &Functions::new(), &|n| q.get(n).flatten())
        .expect("the target");
    assert_eq!(v, Scalar::Number(4.0 + 19_999.0));
}

#[test]
fn every_function_of_the_table_is_called_by_its_name_with_its_arity() {
    use crate::engine::functions::Func;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    let mut names = std::collections::HashSet::new();
    for f in Func::ALL {
        assert!(names.insert(f.name()), "{} listed twice", f.name());
        assert_eq!(Func::named(f.name()), Some(f));
        // a value by hand for each (a match without a catch-all: a new function needs one)
        let (args, want) = match f {
            Func::Sqrt => ("4", 2.0),
            Func::Exp => ("0", 1.0),
            Func::Ln => ("1", 0.0),
            Func::Log10 => ("100", 2.0),
            Func::Pow => ("2, 3", 8.0),
            Func::Sin => ("0", 0.0),
            Func::Cos => ("0", 1.0),
            Func::Tan => ("0", 0.0),
            Func::Asin => ("1", FRAC_PI_2),
            Func::Acos => ("1", 0.0),
            Func::Atan => ("1", FRAC_PI_4),
            Func::Atan2 => ("1, 1", FRAC_PI_4),
            Func::Abs => ("-3", 3.0),
            Func::Min => ("3, 1, 2", 1.0),
            Func::Max => ("3, 1, 2", 3.0),
            Func::Floor => ("1.5", 1.0),
            Func::Ceil => ("1.5", 2.0),
            Func::Round => ("2.5", 3.0),
            Func::Deg => ("3.141592653589793", 180.0),
            Func::Rad => ("180", PI),
            Func::Erf => ("0", 0.0),
            Func::NormCdf => ("0", 0.5),
            Func::Pi => ("", PI),
            Func::If => ("false, 1, 2", 2.0),
        };
        let call = format!("{}({args})", f.name());
        let r = eval(&[("y", call.as_str())]).unwrap_or_else(|e| panic!("{call}: {e:?}"));
        assert_eq!(r[0].1, Scalar::Number(want), "{call}");
        // one argument too many is refused where the count is bounded
        let (_, hi) = f.arity();
        if hi != usize::MAX {
            let extra = vec!["0.5"; hi + 1].join(", ");
            let bad = format!("{}({extra})", f.name());
            assert!(eval(&[("y", bad.as_str())]).is_err(), "{bad}");
        }
    }
    assert_eq!(names.len(), Func::ALL.len());
}
