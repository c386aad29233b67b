//! `semantics::fmod_two_pi` against the library `fmod` (`%`, what navground's angle
//! normalisation calls) on every f32 of the domain where it avoids the call, 2π <= |a| <= 4π
//! (both signs, the two boundaries included, where it falls back): 16.9 M values, bit for bit
//! (signed zeros included). Runs in about a second.

use navsim::core::f32math::TWO_PI_F;
use navsim::semantics::fmod_two_pi;

/// The run-time library's `fmod(a, 2π)`: `black_box` keeps the compiler from folding `%` at
/// build time, which gives a NaN of the other sign than the library for `inf % 2π`.
fn library_fmod(a: f32) -> f32 {
    std::hint::black_box(a) % TWO_PI_F
}

#[test]
fn fmod_two_pi_equals_fmod_on_its_whole_domain() {
    let (lo, hi) = (TWO_PI_F.to_bits(), (2.0 * TWO_PI_F).to_bits());
    let mut checked = 0u64;
    for bits in lo..=hi {
        for a in [f32::from_bits(bits), -f32::from_bits(bits)] {
            let (got, want) = (fmod_two_pi(a), library_fmod(a));
            assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "a = {a:e}: {got:e} vs fmod {want:e}"
            );
            checked += 1;
        }
    }
    // 2^23 binades' worth: [2π, 4π) spans parts of [4, 8) and [8, 16).
    assert_eq!(checked, 2 * (hi - lo + 1) as u64);
    assert!(checked > 16_000_000, "{checked}");
    // Outside the domain it is fmod itself.
    for a in [
        0.0f32,
        -0.0,
        1.0,
        TWO_PI_F * 3.0,
        1e30,
        f32::INFINITY,
        f32::NAN,
    ] {
        assert_eq!(fmod_two_pi(a).to_bits(), library_fmod(a).to_bits(), "{a}");
    }
}
