fn main() {
    eprintln!("ipu-service: not yet wired");
    std::process::exit(2);
}
