//! `pelvic-assist`: simulate a design, optimize one, run the paper's study, build the FMU.
//! Everything is in the library's [`pelvic_assist::cli`].

fn main() -> std::process::ExitCode {
    pelvic_assist::cli::main()
}
