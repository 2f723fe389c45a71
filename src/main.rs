fn main() {
    std::process::exit(sadr::cli::main());
}
