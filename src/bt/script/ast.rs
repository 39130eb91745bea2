use crate::bt::ports::Value;

/// Binary operators other than comparisons (those chain, see [`Expr::Compare`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    Or,
    And,
    BitOr,
    BitXor,
    BitAnd,
    Add,
    Sub,
    /// `..`, string concatenation.
    Concat,
    Mul,
    Div,
}

/// Comparison operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CmpOp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

/// Prefix operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnaryOp {
    /// `!`
    Not,
    /// `-`
    Neg,
    /// `~`, bitwise complement.
    Complement,
}

/// Assignment operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AssignOp {
    /// `:=` creates the entry if needed.
    Create,
    /// `=` needs the entry to exist.
    Set,
    /// `+=` and friends, on an existing entry.
    Update(BinOp),
}

#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    Literal(Value),
    /// A blackboard entry or, when no entry has that name, an enum.
    Name(String),
    Unary(UnaryOp, Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `a < b <= c` is `a < b && b <= c`, each operand evaluated once and
    /// the rest not evaluated once a comparison is false (BehaviorTree.CPP).
    Compare(Box<Expr>, Vec<(CmpOp, Expr)>),
    Ternary(Box<Expr>, Box<Expr>, Box<Expr>),
    Assign(AssignOp, String, Box<Expr>),
}
