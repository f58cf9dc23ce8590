//! This process's memory, as Linux reports it (`None` elsewhere).

/// Resident memory now, in bytes.
pub fn resident_bytes() -> Option<f64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: f64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096.0)
}

/// The peak resident memory so far, in bytes.
pub fn peak_resident_bytes() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn touching_64_mb_raises_the_resident_and_peak_memory() {
        let Some(before) = resident_bytes() else {
            return; // not Linux: nothing to read
        };
        let block = vec![1u8; 64 << 20];
        let after = resident_bytes().unwrap();
        assert!(after - before > 60e6, "resident grew by {}", after - before);
        assert!(peak_resident_bytes().unwrap() >= after);
        drop(block);
    }
}
