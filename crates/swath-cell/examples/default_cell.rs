//! Prints the built-in simulated cell as TOML: a starting point for a real cell file.
//! `cargo run -p swath-cell --example default_cell > cell.toml`

fn main() -> Result<(), swath_cell::Error> {
    print!("{}", swath_cell::CellConfig::default().to_toml_string()?);
    Ok(())
}
