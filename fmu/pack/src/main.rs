//! `cdpr-pack`: pack FMUs (and an SSP) from shared libraries built with
//! `fmi2_export::export_fmu!`. The description of each model is read from its library, so
//! this binary links none of the adapters. Run `cdpr-pack --help`; the command line is
//! [`cdpr_pack::cli`].

fn main() -> std::process::ExitCode {
    cdpr_pack::cli::main(std::env::args().skip(1))
}
