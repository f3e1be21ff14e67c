//! Unit tests of `plan`.

use super::*;

#[test]
fn quoting_makes_one_inert_word() {
    assert_eq!(shell_quote("plain/path-1.toml"), "plain/path-1.toml");
    assert_eq!(shell_quote(""), "''");
    assert_eq!(shell_quote("a b"), "'a b'");
    assert_eq!(shell_quote("$(rm -rf ~)"), "'$(rm -rf ~)'");
    assert_eq!(shell_quote("it's"), r"'it'\''s'");
    assert_eq!(shell_quote("`x`;y"), "'`x`;y'");
}

#[test]
fn slurm_times_are_read_as_sbatch_reads_them() {
    assert_eq!(parse_slurm_time("90"), Ok(5400));
    assert_eq!(parse_slurm_time("10:30"), Ok(630));
    assert_eq!(parse_slurm_time("01:00:00"), Ok(3600));
    assert_eq!(parse_slurm_time("2-12"), Ok(2 * 86_400 + 12 * 3600));
    assert_eq!(parse_slurm_time("1-00:30"), Ok(86_400 + 1800));
    assert_eq!(parse_slurm_time("1-00:00:01"), Ok(86_401));
    for bad in ["", "1h", "1:2:3:4", "-1", "0", "1-", "a:b", "1 h"] {
        assert!(parse_slurm_time(bad).is_err(), "{bad}");
    }
}

#[test]
fn memory_and_names_are_checked() {
    for ok in ["500M", "2G", "4096", "1t"] {
        assert!(check_mem(ok).is_ok(), "{ok}");
    }
    for bad in ["", "G", "2GB", "0", "1.5G", "2G\n#SBATCH --x"] {
        assert!(check_mem(bad).is_err(), "{bad:?}");
    }
    assert!(check_name("--partition", "gpu-a100").is_ok());
    assert!(check_name("--account", "proj 1").is_err());
    assert!(check_name("--account", "a\nrm").is_err());
    assert_eq!(job_name("my sweep $(x)\n"), "tethys-my_sweep___x__");
}
