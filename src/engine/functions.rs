//! The functions plugin formulas may call: one enum, [`Func`], whose every property (name,
//! signature, description, how it evaluates and so how many arguments it takes) is a `match`
//! without a catch-all, so that a new function cannot be listed without being evaluated, or
//! evaluated without being documented.

use evalexpr::{EvalexprError, Function, Value};

/// A function of the formula dialect.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    /// √x.
    Sqrt,
    /// eˣ.
    Exp,
    /// ln x.
    Ln,
    /// log₁₀ x.
    Log10,
    /// xʸ.
    Pow,
    /// sin x (radians).
    Sin,
    /// cos x (radians).
    Cos,
    /// tan x (radians).
    Tan,
    /// asin x.
    Asin,
    /// acos x.
    Acos,
    /// atan x.
    Atan,
    /// atan2(y, x).
    Atan2,
    /// |x|.
    Abs,
    /// The smallest argument.
    Min,
    /// The largest argument.
    Max,
    /// ⌊x⌋.
    Floor,
    /// ⌈x⌉.
    Ceil,
    /// x rounded half away from zero.
    Round,
    /// Radians to degrees.
    Deg,
    /// Degrees to radians.
    Rad,
    /// The error function.
    Erf,
    /// The standard normal cumulative distribution.
    NormCdf,
    /// π.
    Pi,
    /// if(c, a, b) (evalexpr's own).
    If,
}

/// How a function evaluates.
pub enum Eval {
    /// f(x).
    Unary(fn(f64) -> f64),
    /// f(x, y).
    Binary(fn(f64, f64) -> f64),
    /// f folded over one or more arguments.
    Fold(fn(f64, f64) -> f64),
    /// A constant, no argument.
    Constant(f64),
    /// evalexpr's own `if(c, a, b)`.
    Conditional,
}

/// Φ(x) = ½ erfc(−x/√2) (statrs).
fn norm_cdf(x: f64) -> f64 {
    0.5 * statrs::function::erf::erfc(-x / std::f64::consts::SQRT_2)
}

impl Func {
    /// Every function, in the order `seakeep models` lists them.
    pub const ALL: [Func; 24] = [
        Func::Sqrt,
        Func::Exp,
        Func::Ln,
        Func::Log10,
        Func::Pow,
        Func::Sin,
        Func::Cos,
        Func::Tan,
        Func::Asin,
        Func::Acos,
        Func::Atan,
        Func::Atan2,
        Func::Abs,
        Func::Min,
        Func::Max,
        Func::Floor,
        Func::Ceil,
        Func::Round,
        Func::Deg,
        Func::Rad,
        Func::Erf,
        Func::NormCdf,
        Func::Pi,
        Func::If,
    ];

    /// The name a formula calls it by.
    ///
    /// ```
    /// use seakeep::engine::functions::Func;
    /// assert_eq!(Func::NormCdf.name(), "norm_cdf");
    /// assert_eq!(Func::named("log10"), Some(Func::Log10));
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Func::Sqrt => "sqrt",
            Func::Exp => "exp",
            Func::Ln => "ln",
            Func::Log10 => "log10",
            Func::Pow => "pow",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Atan => "atan",
            Func::Atan2 => "atan2",
            Func::Abs => "abs",
            Func::Min => "min",
            Func::Max => "max",
            Func::Floor => "floor",
            Func::Ceil => "ceil",
            Func::Round => "round",
            Func::Deg => "deg",
            Func::Rad => "rad",
            Func::Erf => "erf",
            Func::NormCdf => "norm_cdf",
            Func::Pi => "pi",
            Func::If => "if",
        }
    }

    /// The function called `name`.
    pub fn named(name: &str) -> Option<Func> {
        Func::ALL.into_iter().find(|f| f.name() == name)
    }

    /// The call as the listing shows it (`atan2(y, x)`).
    pub fn signature(self) -> &'static str {
        match self {
            Func::Sqrt => "sqrt(x)",
            Func::Exp => "exp(x)",
            Func::Ln => "ln(x)",
            Func::Log10 => "log10(x)",
            Func::Pow => "pow(x, y)",
            Func::Sin => "sin(x)",
            Func::Cos => "cos(x)",
            Func::Tan => "tan(x)",
            Func::Asin => "asin(x)",
            Func::Acos => "acos(x)",
            Func::Atan => "atan(x)",
            Func::Atan2 => "atan2(y, x)",
            Func::Abs => "abs(x)",
            Func::Min => "min(a, b, …)",
            Func::Max => "max(a, b, …)",
            Func::Floor => "floor(x)",
            Func::Ceil => "ceil(x)",
            Func::Round => "round(x)",
            Func::Deg => "deg(x)",
            Func::Rad => "rad(x)",
            Func::Erf => "erf(x)",
            Func::NormCdf => "norm_cdf(x)",
            Func::Pi => "pi()",
            Func::If => "if(c, a, b)",
        }
    }

    /// What it computes, in one line (functions listed together share theirs).
    pub fn description(self) -> &'static str {
        match self {
            Func::Sqrt => "square root",
            Func::Exp => "e to the power x",
            Func::Ln => "natural logarithm",
            Func::Log10 => "decimal logarithm",
            Func::Pow => "x to the power y (same as x ^ y)",
            Func::Sin | Func::Cos | Func::Tan => "trigonometric functions of an angle in radians",
            Func::Asin | Func::Acos | Func::Atan => "inverse trigonometric functions, radians",
            Func::Atan2 => "angle of the point (x, y), radians",
            Func::Abs => "absolute value",
            Func::Min | Func::Max => "smallest and largest argument",
            Func::Floor | Func::Ceil | Func::Round => "rounding",
            Func::Deg | Func::Rad => "radians to degrees, degrees to radians",
            Func::Erf => "error function (statrs)",
            Func::NormCdf => "standard normal cumulative distribution (statrs)",
            Func::Pi => "π",
            Func::If => "a when c is true, else b",
        }
    }

    /// How it evaluates.
    pub fn eval(self) -> Eval {
        match self {
            Func::Sqrt => Eval::Unary(f64::sqrt),
            Func::Exp => Eval::Unary(f64::exp),
            Func::Ln => Eval::Unary(f64::ln),
            Func::Log10 => Eval::Unary(f64::log10),
            Func::Pow => Eval::Binary(f64::powf),
            Func::Sin => Eval::Unary(f64::sin),
            Func::Cos => Eval::Unary(f64::cos),
            Func::Tan => Eval::Unary(f64::tan),
            Func::Asin => Eval::Unary(f64::asin),
            Func::Acos => Eval::Unary(f64::acos),
            Func::Atan => Eval::Unary(f64::atan),
            Func::Atan2 => Eval::Binary(f64::atan2),
            Func::Abs => Eval::Unary(f64::abs),
            Func::Min => Eval::Fold(f64::min),
            Func::Max => Eval::Fold(f64::max),
            Func::Floor => Eval::Unary(f64::floor),
            Func::Ceil => Eval::Unary(f64::ceil),
            Func::Round => Eval::Unary(f64::round),
            Func::Deg => Eval::Unary(f64::to_degrees),
            Func::Rad => Eval::Unary(f64::to_radians),
            Func::Erf => Eval::Unary(statrs::function::erf::erf),
            Func::NormCdf => Eval::Unary(norm_cdf),
            Func::Pi => Eval::Constant(std::f64::consts::PI),
            Func::If => Eval::Conditional,
        }
    }

    /// (least, most) arguments, from how it evaluates.
    ///
    /// ```
    /// use seakeep::engine::functions::Func;
    /// assert_eq!(Func::Atan2.arity(), (2, 2));
    /// assert_eq!(Func::Max.arity(), (1, usize::MAX));
    /// assert_eq!(Func::Pi.arity(), (0, 0));
    /// ```
    pub fn arity(self) -> (usize, usize) {
        match self.eval() {
            Eval::Unary(_) => (1, 1),
            Eval::Binary(_) => (2, 2),
            Eval::Fold(_) => (1, usize::MAX),
            Eval::Constant(_) => (0, 0),
            Eval::Conditional => (3, 3),
        }
    }

    /// The evalexpr function to register under [`Func::name`] (`None` for evalexpr's own
    /// `if`).
    pub fn function(self) -> Option<Function> {
        let f = match self.eval() {
            Eval::Unary(f) => Function::new(move |a| Ok(Value::Float(f(a.as_number()?)))),
            Eval::Binary(f) => Function::new(move |a| {
                let v = numbers(a)?;
                if v.len() != 2 {
                    return Err(EvalexprError::WrongFunctionArgumentAmount {
                        expected: 2..=2,
                        actual: v.len(),
                    });
                }
                Ok(Value::Float(f(v[0], v[1])))
            }),
            Eval::Fold(f) => Function::new(move |a| {
                let v = numbers(a)?;
                v.iter().copied().reduce(f).map(Value::Float).ok_or(
                    EvalexprError::WrongFunctionArgumentAmount {
                        expected: 1..=usize::MAX,
                        actual: 0,
                    },
                )
            }),
            Eval::Constant(c) => Function::new(move |_| Ok(Value::Float(c))),
            Eval::Conditional => return None,
        };
        Some(f)
    }
}

/// The numbers of an argument (a tuple, or one value).
fn numbers(v: &Value) -> Result<Vec<f64>, EvalexprError> {
    match v {
        Value::Tuple(t) => t.iter().map(Value::as_number).collect(),
        other => Ok(vec![other.as_number()?]),
    }
}

/// The functions as `seakeep models` lists them: (signatures, description), the consecutive
/// functions of one description on one line (`sin(x), cos(x), tan(x)`).
///
/// ```
/// let listing = seakeep::engine::functions::listing();
/// assert_eq!(listing[0], ("sqrt(x)".to_string(), "square root"));
/// assert!(listing.iter().any(|(f, _)| f == "sin(x), cos(x), tan(x)"));
/// ```
pub fn listing() -> Vec<(String, &'static str)> {
    let mut out: Vec<(String, &'static str)> = Vec::new();
    for f in Func::ALL {
        match out.last_mut() {
            Some((sig, d)) if *d == f.description() => {
                sig.push_str(", ");
                sig.push_str(f.signature());
            }
            _ => out.push((f.signature().to_string(), f.description())),
        }
    }
    out
}
