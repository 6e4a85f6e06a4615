//! The strict legacy readers (`tests/common/legacy/readers.rs`) reject the deviations they are
//! meant to catch, and accept what gfortran writes.

mod common;
#[path = "common/legacy/mod.rs"]
mod legacy;

use legacy::readers::{
    check_matlabin, e16_8, es13_7, indat_records, ld_r4_modern, matlab_load, read_fixed,
    textread_dt, DT_HEADER,
};
use sphysics::io::Dim;

/// A valid 2D row, as the Fortran writes it (Case1 IPART).
const ROW: &str = "  0.00000000E+00  0.29999999E-01  0.00000000E+00  0.00000000E+00  0.10092794E+04  0.18720812E+05  0.44999999E+00";

#[test]
fn e16_8_reader_accepts_gfortran_fields() {
    assert_eq!(e16_8("  0.30000000E-01").unwrap(), 0.03);
    assert_eq!(e16_8(" -0.38686969E+05").unwrap(), -38686.969);
    assert_eq!(e16_8("  0.00000000E+00").unwrap(), 0.0);
    assert_eq!(e16_8("  0.12345678+100").unwrap(), 0.12345678e100);
    assert_eq!(e16_8(" -0.12345678-123").unwrap(), -0.12345678e-123);
    let r = read_fixed(&format!("{ROW}\n{ROW}\n"), 7).unwrap();
    assert_eq!(r.len(), 2);
    assert_eq!(r[1][4], 1009.2794);
}

#[test]
fn e16_8_reader_rejects_deviations() {
    let bad_fields = [
        (" 0.30000000E-01 ", "shifted one column left"),
        ("   0.30000000E-0", "shifted one column right"),
        ("  0.3000000E-01", "15 characters"),
        ("   0.3000000E-01", "7 mantissa digits, right-justified"),
        ("      0.30000000", "missing exponent"),
        ("  0.30000000    ", "missing exponent, left-justified"),
        ("  0.30000000e-01", "lowercase e"),
        ("  0.30000000D-01", "D exponent"),
        ("  0.30000000E-1 ", "one exponent digit"),
        ("  0.03000000E+00", "not normalised"),
        ("  3.00000000E-02", "1P scale (es16.8)"),
        ("  0.00000000E+05", "zero with exponent"),
        (
            "  0.30000000-001",
            "3-digit exponent without E for a small exponent",
        ),
        (" +0.30000000E-01", "plus sign"),
        ("   .30000000E-01", "no leading zero"),
        ("  0.3000000 E-01", "blank inside"),
        ("             NaN", "NaN"),
        ("        Infinity", "Infinity"),
        ("****************", "overflow asterisks"),
    ];
    for (f, why) in bad_fields {
        assert!(e16_8(f).is_err(), "e16.8 accepted {f:?} ({why})");
    }
    let shift = {
        // One field moved one column left inside an otherwise valid line of the right length.
        let mut s = ROW.to_string();
        s.replace_range(32..48, " 0.00000000E+00 ");
        s
    };
    let short_field = ROW.replacen("  0.29999999E-01", "  0.2999999E-01", 1);
    let bad_files = [
        (format!("{shift}\n"), "a field shifted by a column"),
        (format!("{short_field}\n"), "a 15-character field"),
        (format!("{ROW} \n"), "trailing blank"),
        (format!("{ROW}\r\n"), "CRLF"),
        (ROW.to_string(), "no final line end"),
        (format!("{ROW}\n\n{ROW}\n"), "blank line"),
        (format!("{ROW}\n{}\n", &ROW[..96]), "a short row"),
        (format!("{ROW}{}\n", &ROW[..16]), "8 fields"),
        (String::new(), "empty"),
    ];
    for (t, why) in &bad_files {
        assert!(read_fixed(t, 7).is_err(), "(7e16.8) accepted {why}");
    }
    // 2D rows are not 3D rows.
    assert!(read_fixed(&format!("{ROW}\n"), 9).is_err());
}

#[test]
fn matlab_load_and_textread_reject_deviations() {
    assert_eq!(
        matlab_load("1 2.5\n-3.0E+02 .5\n").unwrap(),
        vec![vec![1.0, 2.5], vec![-300.0, 0.5]]
    );
    for (t, why) in [
        ("1 2\n3\n", "ragged"),
        ("1 2\n\n3 4\n", "blank line in the middle"),
        ("x y\n1 2\n", "header"),
        ("1 2\n3 NaN\n", "NaN"),
        ("1 2\n3 4", "no final line end"),
        ("1 2\r\n3 4\r\n", "CR"),
        ("1 2\n3 0.12345678+100\n", "E-less exponent"),
        ("1 2\n3 4\n\n", "trailing blank line"),
        ("", "empty"),
    ] {
        assert!(matlab_load(t).is_err(), "load accepted {why}");
    }
    let row = "  0.100174859       2.30201893E-02   8.39838351E-04   1.67967679E-04";
    assert_eq!(
        textread_dt(&format!("{DT_HEADER}\n{row}\n")).unwrap()[0][1],
        2.30201893E-02
    );
    for (t, why) in [
        (format!("{row}\n{row}\n"), "no header"),
        (format!("{DT_HEADER}\n{}\n", &row[..51]), "3 columns"),
        (format!("{DT_HEADER}\n{row} 1.0\n"), "5 columns"),
        (format!("{DT_HEADER}\n{row}\n\n"), "blank line"),
        (
            format!("{DT_HEADER}\n{}\n", row.replace("E-02", "D-02")),
            "D exponent",
        ),
    ] {
        assert!(textread_dt(&t).is_err(), "textread accepted {why}");
    }
    // The Fortran's list-directed REAL(4) items, and deviations from them.
    assert_eq!(ld_r4_modern("  0.100174859    ").unwrap(), 0.100174859);
    assert_eq!(ld_r4_modern("   2.30201893E-02").unwrap(), 2.30201893E-02);
    assert_eq!(ld_r4_modern("   0.00000000    ").unwrap(), 0.0);
    assert_eq!(ld_r4_modern("   100000000.    ").unwrap(), 1e8);
    for s in [
        "  0.10017486     ",
        "  0.100174859   ",
        "   1.00174859E-01",
        "   2.3020189E-02 ",
        " 0.0230201893    ",
        "  2.30201893E-02 ",
        "  0.000000000    ",
    ] {
        assert!(ld_r4_modern(s).is_err(), "LD REAL(4) accepted {s:?}");
    }
    assert!(es13_7("3.0000000E-02").is_ok());
    for s in [
        " 3.0000000E-02",
        "3.000000E-02",
        "3.0000000E-2",
        "0.0300000    ",
    ] {
        assert!(es13_7(s).is_err(), "es13.7 accepted {s:?}");
    }
    // matlabin values must match INDAT, in the documented order.
    let fx = common::fixtures().join("sphysics2d/Case1/gen");
    let ind = indat_records(
        &std::fs::read_to_string(fx.join("INDAT")).unwrap(),
        Dim::Two,
    )
    .unwrap();
    let ml = std::fs::read_to_string(fx.join("matlabin")).unwrap();
    check_matlabin(&ml, &ind, Dim::Two).unwrap();
    let lines: Vec<&str> = ml.lines().collect();
    let mut swapped = lines.clone();
    swapped.swap(5, 0);
    assert!(
        check_matlabin(&(swapped.join("\n") + "\n"), &ind, Dim::Two).is_err(),
        "np/nb swap"
    );
    let mut changed = lines.clone();
    changed[1] = "   4.10000000    ";
    assert!(
        check_matlabin(&(changed.join("\n") + "\n"), &ind, Dim::Two).is_err(),
        "vlx changed"
    );
    assert!(
        check_matlabin(&(lines[..6].join("\n") + "\n"), &ind, Dim::Two).is_err(),
        "6 lines"
    );
}
