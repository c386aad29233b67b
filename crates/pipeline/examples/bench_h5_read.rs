//! Reads every run of a navground data.h5 with toposafe's reader (hdf5-pure) and prints the time
//! of the read alone (no entropy): the Rust side of `scripts/bench_h5_read.sh`.
//!
//! `cargo run --release -p pipeline --example bench_h5_read -- DATA.h5`

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: bench_h5_read DATA.h5")?;
    let t = std::time::Instant::now();
    let rec = pipeline::import::Recording::open(std::path::Path::new(&path))?;
    let mut values = 0usize;
    let mut checksum = 0f64;
    for g in &rec.groups {
        let run = rec.read_run(g)?;
        values += run.xy.len();
        checksum += run.xy.iter().sum::<f64>();
    }
    let s = t.elapsed().as_secs_f64();
    println!(
        "hdf5-pure: {} runs, {values} coordinates, checksum {checksum:.6}, {s:.3} s",
        rec.groups.len()
    );
    Ok(())
}
