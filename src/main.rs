//! The `seakeep` command line; see [`seakeep::cli`].

fn main() -> std::process::ExitCode {
    seakeep::cli::main()
}
