//! Instantiating and freeing the FMU does not grow the process' memory. Its own test binary,
//! so that no other test allocates in the same process while the resident size is measured.

mod support;

use std::ptr::null_mut;
use support::*;

#[test]
fn instantiate_free_cycles_do_not_grow_memory() {
    let once = |k: usize| {
        let i = fmu().instance("cycle");
        assert_eq!(i.set_real_by("device.f_g", 600.0), OK);
        if k % 50 == 0 {
            i.init(0.0, None);
            assert_eq!(i.do_step(0.0, 0.01), OK);
        }
        let mut s: State = null_mut();
        assert_eq!(i.get_state(&mut s), OK); // left to fmi2FreeInstance
        let _ = i.serialize(s);
    };
    for k in 0..200 {
        once(k);
    }
    let before = rss_bytes();
    for k in 0..2000 {
        once(k);
    }
    let after = rss_bytes();
    let grown = after.saturating_sub(before);
    eprintln!("RSS before {before} B, after 2000 cycles {after} B (+{grown} B)");
    assert!(
        grown < 8 << 20,
        "2000 instantiate/free cycles grew RSS by {grown} bytes"
    );
}
