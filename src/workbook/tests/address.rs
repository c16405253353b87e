use super::*;
#[test]
fn addresses() {
    assert_eq!(address(0, 0), "A1");
    assert_eq!(address(6, 2), "C7");
    assert_eq!(address(9, 25), "Z10");
    assert_eq!(address(0, 26), "AA1");
    assert_eq!(address(0, 701), "ZZ1");
    assert_eq!(address(0, 702), "AAA1");
}
#[test]
fn display() {
    let p = Problem::cell("Main", 6, 2, "'lpp_m' must be a positive number").with_key("lpp_m");
    assert_eq!(p.to_string(), "Main!C7: 'lpp_m' must be a positive number");
}
