fn main() {
    eprintln!("ipu: not yet wired");
    std::process::exit(2);
}
