//! CSV loading: headers, delimiters, labels, missing values, row ranges, malformed files.

use somkit_io::csv::{self, CsvOptions, Header};
use somkit_io::LoadErrorKind;

use crate::common::{gzip, message, same_bits, temp_file};

fn read(text: &str, options: &CsvOptions) -> somkit_io::Result<somkit_io::Dataset> {
    csv::read_from(text.as_bytes(), options)
}

#[test]
fn reads_a_header_and_numbers() {
    let data = read("x,y\n1,2\n3.5,-4e-2\n", &CsvOptions::new()).unwrap();
    assert_eq!((data.rows(), data.dim()), (2, 2));
    assert_eq!(data.values(), &[1.0, 2.0, 3.5, -0.04]);
    assert_eq!(data.feature_names().unwrap(), ["x", "y"]);
    assert!(data.labels().is_none());
}

#[test]
fn auto_detects_a_missing_header() {
    let data = read("1,2\n3,4\n", &CsvOptions::new()).unwrap();
    assert_eq!(data.rows(), 2);
    assert!(data.feature_names().is_none());
}

#[test]
fn auto_reads_a_numeric_header_as_data_unless_told() {
    let text = "1,2\n3,4\n";
    assert_eq!(read(text, &CsvOptions::new()).unwrap().rows(), 2);
    let data = read(text, &CsvOptions::new().header(Header::Present)).unwrap();
    assert_eq!(data.rows(), 1);
    assert_eq!(data.feature_names().unwrap(), ["1", "2"]);
}

#[test]
fn header_absent_makes_the_first_row_data() {
    let err = read("x,y\n1,2\n", &CsvOptions::new().header(Header::Absent));
    assert_eq!(
        message(err),
        "line 1, column 1: cannot read \"x\" as a number"
    );
}

#[test]
fn reads_other_delimiters_and_crlf() {
    let data = read("a;b\r\n1;2\r\n3;4\r\n", &CsvOptions::new().delimiter(b';')).unwrap();
    assert_eq!(data.values(), &[1.0, 2.0, 3.0, 4.0]);
    let data = read("a\tb\n1\t2\n", &CsvOptions::new().delimiter(b'\t')).unwrap();
    assert_eq!(data.values(), &[1.0, 2.0]);
}

#[test]
fn skips_a_byte_order_mark_and_blank_lines() {
    let data = read("\u{feff}x,y\n\n1,2\n\n3,4\n", &CsvOptions::new()).unwrap();
    assert_eq!(data.feature_names().unwrap(), ["x", "y"]);
    assert_eq!(data.rows(), 2);
}

#[test]
fn label_by_name_anywhere_in_the_row() {
    let text = "r,name,g\n0,\"dark, grey\",0.33\n1,white,1\n";
    let data = read(text, &CsvOptions::new().label_name("name")).unwrap();
    assert_eq!(data.dim(), 2);
    assert_eq!(data.values(), &[0.0, 0.33, 1.0, 1.0]);
    assert_eq!(data.labels().unwrap(), ["dark, grey", "white"]);
    assert_eq!(data.feature_names().unwrap(), ["r", "g"]);
}

#[test]
fn label_by_index_with_and_without_header() {
    let data = read("a,1,2\nb,3,4\n", &CsvOptions::new().label_index(0)).unwrap();
    assert!(
        data.feature_names().is_none(),
        "label column ignored by auto-detection"
    );
    assert_eq!(data.labels().unwrap(), ["a", "b"]);
    assert_eq!(data.values(), &[1.0, 2.0, 3.0, 4.0]);

    let data = read(
        "x,y,digit\n1,2,7\n3,4,1\n",
        &CsvOptions::new().label_index(2),
    )
    .unwrap();
    assert_eq!(data.feature_names().unwrap(), ["x", "y"]);
    assert_eq!(data.labels().unwrap(), ["7", "1"]);
}

#[test]
fn marks_missing_values_as_nan() {
    let data = read("a,b,c,d,e,f\n,NA,nan,NaN, na ,1\n", &CsvOptions::new()).unwrap();
    assert_eq!(data.missing_count(), 5);
    assert_eq!(data.row(0)[5], 1.0);
}

#[test]
fn not_a_number_names_line_column_and_header() {
    let err = read("r,g,b\n0,0,0\n0,abc,0\n", &CsvOptions::new());
    assert_eq!(
        message(err),
        "line 3, column 2 (\"g\"): cannot read \"abc\" as a number"
    );
}

#[test]
fn infinite_and_out_of_range_numbers_are_errors() {
    let err = read("x,y\n1,1e39\n", &CsvOptions::new());
    assert_eq!(
        message(err),
        "line 2, column 2 (\"y\"): \"1e39\" is not a finite f32 (infinite or out of range)"
    );
    let err = read("1,-inf\n", &CsvOptions::new());
    assert_eq!(
        message(err),
        "line 1, column 2: \"-inf\" is not a finite f32 (infinite or out of range)"
    );
}

#[test]
fn ragged_rows_are_errors_with_line_numbers() {
    let err = read("x,y,z\n1,2,3\n4,5\n", &CsvOptions::new());
    assert_eq!(message(err), "line 3 has 2 fields, expected 3 as on line 1");
    let err = read("1,2\n3,4,5\n", &CsvOptions::new());
    assert_eq!(message(err), "line 2 has 3 fields, expected 2 as on line 1");
}

#[test]
fn empty_and_header_only_files_are_errors() {
    assert_eq!(message(read("", &CsvOptions::new())), "the file is empty");
    assert_eq!(
        message(read("\n\n", &CsvOptions::new())),
        "the file is empty"
    );
    let err = read("x,y\n", &CsvOptions::new());
    assert!(matches!(
        err.as_ref().unwrap_err().kind(),
        LoadErrorKind::NoDataRows
    ));
    assert_eq!(message(err), "the file has a header but no data rows");
    let err = read("x,y\n", &CsvOptions::new().rows(0..0));
    assert_eq!(message(err), "the file has a header but no data rows");
}

#[test]
fn label_column_errors() {
    let err = read("1,2\n", &CsvOptions::new().label_name("name"));
    assert_eq!(
        message(err),
        "the label column \"name\" is chosen by name, but the file has no header row"
    );
    let err = read("x,y\n1,2\n", &CsvOptions::new().label_name("label"));
    assert_eq!(
        message(err),
        "the header has no column named \"label\" (columns: x, y)"
    );
    let err = read("a,x,a\n1,2,3\n", &CsvOptions::new().label_name("a"));
    assert_eq!(
        message(err),
        "the header has 2 columns named \"a\": choose the label column by index"
    );
    let err = read("1,2,3\n", &CsvOptions::new().label_index(5));
    assert_eq!(
        message(err),
        "label column index 5 is out of range: the rows have 3 columns (indices from 0)"
    );
    let err = read("name\nblack\n", &CsvOptions::new().label_name("name"));
    assert_eq!(message(err), "the data has no feature columns");
}

#[test]
fn refuses_a_delimiter_that_cannot_work() {
    let err = read("1,2\n", &CsvOptions::new().delimiter(b'"'));
    assert_eq!(
        message(err),
        "invalid option: the delimiter '\"' cannot separate fields"
    );
}

#[test]
fn invalid_utf8_is_an_error_with_its_line() {
    let err = csv::read_from(&b"x,y\n1,2\n\xff,3\n"[..], &CsvOptions::new());
    assert_eq!(message(err), "line 3: field 1 is not valid UTF-8");
}

#[test]
fn row_ranges_match_the_full_load() {
    let text = "x,y\n0,0\n1,10\n2,20\n3,30\n4,40\n5,50\n";
    let full = read(text, &CsvOptions::new()).unwrap();
    for start in 0..=6 {
        for end in start..=6 {
            let part = read(text, &CsvOptions::new().rows(start..end)).unwrap();
            assert_eq!(part.rows(), end - start);
            assert!(same_bits(part.values(), &full.values()[start * 2..end * 2]));
            assert_eq!(part.feature_names(), full.feature_names());
        }
    }
}

#[test]
fn row_ranges_keep_labels_aligned() {
    let text = "name,v\na,1\nb,2\nc,3\n";
    let part = read(text, &CsvOptions::new().label_name("name").rows(1..3)).unwrap();
    assert_eq!(part.labels().unwrap(), ["b", "c"]);
    assert_eq!(part.values(), &[2.0, 3.0]);
}

#[test]
fn row_range_errors() {
    let text = "x\n1\n2\n3\n4\n5\n6\n";
    let err = read(text, &CsvOptions::new().rows(2..9));
    assert_eq!(
        message(err),
        "row range 2..9 reaches past the end: the file has 6 rows"
    );
    #[allow(clippy::reversed_empty_ranges)]
    let err = read(text, &CsvOptions::new().rows(4..2));
    assert_eq!(
        message(err),
        "invalid row range 4..2: the start lies after the end"
    );
}

#[test]
fn rows_outside_the_range_are_counted_not_parsed() {
    // A bad value outside the range is not read; a ragged row before it still counts.
    let text = "x,y\n1,oops\n2,2\n3,3\n4,nope\n";
    let part = read(text, &CsvOptions::new().rows(1..3)).unwrap();
    assert_eq!(part.values(), &[2.0, 2.0, 3.0, 3.0]);
    let err = read("x,y\n1\n2,2\n", &CsvOptions::new().rows(1..2));
    assert_eq!(message(err), "line 2 has 1 field, expected 2 as on line 1");
}

#[test]
fn counts_rows_without_parsing() {
    let text = "x,y\n1,a\n2,b\n\n3,c\n";
    assert_eq!(
        csv::count_rows_from(text.as_bytes(), &CsvOptions::new()).unwrap(),
        3
    );
    assert_eq!(
        csv::count_rows_from("1,2\n3,4\n".as_bytes(), &CsvOptions::new()).unwrap(),
        2
    );
}

#[test]
fn loads_files_plain_and_gzipped_with_the_file_in_errors() {
    let text = b"x,y\n1,2\n3,4\n";
    let plain = temp_file("plain.csv", text);
    let zipped = temp_file("zipped.csv.gz", &gzip(text));
    let a = csv::load(&plain, &CsvOptions::new()).unwrap();
    let b = csv::load(&zipped, &CsvOptions::new()).unwrap();
    assert_eq!(a, b);
    assert_eq!(csv::count_rows(&zipped, &CsvOptions::new()).unwrap(), 2);

    let bad = temp_file("bad.csv", b"x\n1\nz\n");
    let err = csv::load(&bad, &CsvOptions::new()).unwrap_err();
    assert_eq!(err.file(), Some(bad.as_path()));
    assert_eq!(
        err.to_string(),
        format!(
            "{}: line 3, column 1 (\"x\"): cannot read \"z\" as a number",
            bad.display()
        )
    );
}

#[test]
fn a_missing_file_is_an_io_error() {
    let err = csv::load("/nonexistent/file.csv", &CsvOptions::new());
    assert_eq!(
        message(err),
        "cannot read the file: No such file or directory (os error 2)"
    );
}
