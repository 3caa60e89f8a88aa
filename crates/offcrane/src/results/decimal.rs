//! The shortest round-trip decimal of an `f64`, laid out in positional
//! notation as Rust's `{}` prints it ("1", "0.00001234", "-0", "NaN",
//! "inf"), written into a fixed-size cell with no allocation and no call
//! to `memcpy`: the time series' CSV writes every number through it.
//!
//! The digits are those of [`zmij`] 1.0.23 (Schubfach with Xiang JunBo's
//! and Dougall Johnson's refinements), whose `to_decimal` and table of
//! powers of ten are ported here line by line, without `unsafe` (zmij is
//! MIT OR Apache-2.0, by Victor Zverovich, ported to Rust by David Tolnay;
//! this project has the same licence). zmij itself only writes text, with
//! an exponent outside 1e-5 … 1e16 and a ".0" after an integer, and moves
//! its digits in place (a `memmove`) for the positional form; here the
//! digits go straight to their place. The tests check the text against
//! the layout of zmij's own text, as the CSV was written before, on many
//! millions of values, and against `{}`.

/// Bytes enough for any `f64` in positional notation: the sign, "0.", 323
/// zeros and one digit (5e-324), rounded up; the CSV writer gives each
/// value a cell of this size.
pub(super) const CELL: usize = 352;

const EXP_MASK: u64 = 0x7ff;
const SIG_BITS: u32 = 52;
const IMPLICIT_BIT: u64 = 1 << SIG_BITS;
/// Bias plus significand bits: the binary exponent is `raw − EXP_OFFSET`.
const EXP_OFFSET: i32 = 1075;
/// zmij's `ExpShiftTable::EXTRA_SHIFT`.
const EXTRA_SHIFT: u32 = 6;
/// A significand of 16 digits (else 15) has an extra leading digit.
const THRESHOLD: u64 = 1_000_000_000_000_000;
/// zmij's `FIXED_DEC_EXP` for `f64`: it writes positional notation for
/// these decimal exponents (of the first digit), an exponent otherwise.
const FIXED_DEC_EXP: std::ops::RangeInclusive<i32> = -5..=15;

#[rustfmt::skip]
const POW10_MINOR: [u64; 28] = [
    0x8000000000000000, 0xa000000000000000, 0xc800000000000000,
    0xfa00000000000000, 0x9c40000000000000, 0xc350000000000000,
    0xf424000000000000, 0x9896800000000000, 0xbebc200000000000,
    0xee6b280000000000, 0x9502f90000000000, 0xba43b74000000000,
    0xe8d4a51000000000, 0x9184e72a00000000, 0xb5e620f480000000,
    0xe35fa931a0000000, 0x8e1bc9bf04000000, 0xb1a2bc2ec5000000,
    0xde0b6b3a76400000, 0x8ac7230489e80000, 0xad78ebc5ac620000,
    0xd8d726b7177a8000, 0x878678326eac9000, 0xa968163f0a57b400,
    0xd3c21bcecceda100, 0x84595161401484a0, 0xa56fa5b99019a5c8,
    0xcecb8f27f4200f3a,
];

/// (high, low) 64 bits of the significands of 10^-303, 10^-275, … 10^313.
#[rustfmt::skip]
const POW10_MAJOR: [(u64, u64); 23] = [
    (0xaf8e5410288e1b6f, 0x07ecf0ae5ee44dda), // -303
    (0xb1442798f49ffb4a, 0x99cd11cfdf41779d), // -275
    (0xb2fe3f0b8599ef07, 0x861fa7e6dcb4aa15), // -247
    (0xb4bca50b065abe63, 0x0fed077a756b53aa), // -219
    (0xb67f6455292cbf08, 0x1a3bc84c17b1d543), // -191
    (0xb84687c269ef3bfb, 0x3d5d514f40eea742), // -163
    (0xba121a4650e4ddeb, 0x92f34d62616ce413), // -135
    (0xbbe226efb628afea, 0x890489f70a55368c), // -107
    (0xbdb6b8e905cb600f, 0x5400e987bbc1c921), //  -79
    (0xbf8fdb78849a5f96, 0xde98520472bdd034), //  -51
    (0xc16d9a0095928a27, 0x75b7053c0f178294), //  -23
    (0xc350000000000000, 0x0000000000000000), //    5
    (0xc5371912364ce305, 0x6c28000000000000), //   33
    (0xc722f0ef9d80aad6, 0x424d3ad2b7b97ef6), //   61
    (0xc913936dd571c84c, 0x03bc3a19cd1e38ea), //   89
    (0xcb090c8001ab551c, 0x5cadf5bfd3072cc6), //  117
    (0xcd036837130890a1, 0x36dba887c37a8c10), //  145
    (0xcf02b2c21207ef2e, 0x94f967e45e03f4bc), //  173
    (0xd106f86e69d785c7, 0xe13336d701beba52), //  201
    (0xd31045a8341ca07c, 0x1ede48111209a051), //  229
    (0xd51ea6fa85785631, 0x552a74227f3ea566), //  257
    (0xd732290fbacaf133, 0xa97c177947ad4096), //  285
    (0xd94ad8b1c7380874, 0x18375281ae7822bc), //  313
];

#[rustfmt::skip]
const POW10_FIXUPS: [u32; 20] = [
    0x0a4e363f, 0x00001840, 0x00006400, 0x24200040, 0x00000000,
    0x0c000000, 0x82c81380, 0x5e4ce01f, 0xd730f60f, 0x0000001b,
    0x00000000, 0xcdf7fffc, 0x6e8201d8, 0x40cd3fd1, 0xdb642501,
    0x00000d0d, 0x14042400, 0x53713840, 0x11781db4, 0x00000000,
];

const POW10_COUNT: usize = 618;
/// The power of ten of entry 0 of [`POW10`].
const POW10_FIRST: i32 = -293;

/// The 128-bit significand of 10^(i − 293), rounded down (Dougall
/// Johnson's method: a 64-bit power times a 128-bit one, then a fix-up bit).
const fn pow10_significand(i: usize) -> (u64, u64) {
    let m = POW10_MINOR[(i + 10) % POW10_MINOR.len()];
    let (h_hi, h_lo) = POW10_MAJOR[(i + 10) / POW10_MINOR.len()];
    let h1 = ((h_lo as u128 * m as u128) >> 64) as u64;
    let c0 = h_lo.wrapping_mul(m);
    let c1 = h1.wrapping_add(h_hi.wrapping_mul(m));
    let c2 = (c1 < h1) as u64 + ((h_hi as u128 * m as u128) >> 64) as u64;
    let (hi, lo) = if (c2 >> 63) != 0 { (c2, c1) } else { ((c2 << 1) | (c1 >> 63), (c1 << 1) | (c0 >> 63)) };
    (hi, lo - ((POW10_FIXUPS[i >> 5] >> (i & 31)) & 1) as u64)
}

/// The significands of 10^-293 … 10^324, computed at compile time.
static POW10: [(u64, u64); POW10_COUNT] = {
    let mut table = [(0, 0); POW10_COUNT];
    let mut i = 0;
    while i < POW10_COUNT {
        table[i] = pow10_significand(i);
        i += 1;
    }
    table
};

/// floor(log10(2^bin_exp)) if regular, floor(log10(3/4 × 2^bin_exp)) if not.
#[inline]
const fn dec_exp_of(bin_exp: i32, regular: bool) -> i32 {
    (bin_exp * 315_653 - (!regular as i32) * 131_072) >> 20
}

/// The shift that gives the scaled significand a fixed fractional part.
#[inline]
const fn exp_shift(bin_exp: i32, dec_exp: i32) -> u32 {
    ((bin_exp + ((-dec_exp * 217_707) >> 16) + 1) as u32).wrapping_add(EXTRA_SHIFT) & 0xff
}

/// For each biased exponent of a regular value (zmij's `ExpShiftTable`,
/// with the decimal exponent beside the shift): the decimal exponent and
/// the shift, one load in place of their arithmetic.
static REGULAR_EXP: [(i16, u8); 2048] = {
    let mut table = [(0, 0); 2048];
    let mut raw_exp = 0;
    while raw_exp < 2048 {
        let bin_exp = raw_exp as i32 - EXP_OFFSET;
        let dec_exp = dec_exp_of(bin_exp, true);
        table[raw_exp] = (dec_exp as i16, exp_shift(bin_exp, dec_exp + 1) as u8);
        raw_exp += 1;
    }
    table
};

#[inline]
fn umul128_add_hi64(x: u64, y: u64, c: u64) -> u64 {
    ((u128::from(x) * u128::from(y) + u128::from(c)) >> 64) as u64
}

/// The high 128 bits of the 192-bit product (x_hi, x_lo) × y.
#[inline]
fn umul192_hi128(x_hi: u64, x_lo: u64, y: u64) -> (u64, u64) {
    let p = u128::from(x_hi) * u128::from(y);
    let lo = (p as u64).wrapping_add(((u128::from(x_lo) * u128::from(y)) >> 64) as u64);
    (((p >> 64) as u64) + u64::from(lo < p as u64), lo)
}

/// zmij's `ToDecimalResult`: the value is `sig` (15 or 16 digits, with a
/// further `last_digit` if `has_last_digit`) × 10^`exp`.
struct Decimal {
    sig: u64,
    exp: i32,
    last_digit: u8,
    has_last_digit: bool,
}

/// zmij's `to_decimal` for `f64`: `bin_sig` × 2^(`raw_exp` − 1075) as the
/// shortest decimal. `None` only if the table had no power (never: every
/// exponent of an `f64` has one).
#[inline]
fn to_decimal(bin_sig: u64, raw_exp: i32, regular: bool) -> Option<Decimal> {
    let (dec_exp, shift) = if regular {
        let &(dec_exp, shift) = REGULAR_EXP.get(raw_exp as usize)?;
        (i32::from(dec_exp), u32::from(shift))
    } else {
        let bin_exp = raw_exp - EXP_OFFSET;
        let dec_exp = dec_exp_of(bin_exp, false);
        (dec_exp, exp_shift(bin_exp, dec_exp + 1))
    };
    let index = usize::try_from(-dec_exp - 1 - POW10_FIRST).ok()?;
    let &(pow10_hi, pow10_lo) = POW10.get(index)?;
    let (p_hi, p_lo) = umul192_hi128(pow10_hi, pow10_lo, bin_sig << (shift & 63));
    let mut integral = p_hi >> EXTRA_SHIFT;
    let fractional = (p_hi << (64 - EXTRA_SHIFT)) | (p_lo >> EXTRA_SHIFT);
    let ulp_shift = (EXTRA_SHIFT + 1).wrapping_sub(shift) & 63;
    if !regular {
        let half_ulp = pow10_hi >> ulp_shift;
        let round_up = half_ulp > u64::MAX - fractional;
        let round_down = (half_ulp >> 1) > fractional;
        integral += u64::from(round_up);
        let mut digit = umul128_add_hi64(fractional, 10, (1 << 63) - 1) as i32;
        let lo = umul128_add_hi64(fractional.wrapping_sub(half_ulp >> 1), 10, !0) as i32;
        if digit < lo {
            digit = lo;
        }
        return Some(Decimal {
            sig: integral,
            exp: dec_exp,
            last_digit: digit as u8,
            has_last_digit: !(round_up || round_down),
        });
    }
    let even = 1 - (bin_sig & 1);
    let half_ulp = (pow10_hi >> ulp_shift) + even;
    let round_up = fractional.wrapping_add(half_ulp) < fractional;
    let round_down = half_ulp > fractional;
    integral += u64::from(round_up);
    let mut digit = umul128_add_hi64(fractional, 10, (1 << 63) + 6) as i32;
    if fractional == (1 << 62) {
        digit = 2; // Round 2.5 to 2.
    }
    Some(Decimal { sig: integral, exp: dec_exp, last_digit: digit as u8, has_last_digit: !(round_up || round_down) })
}

/// The 8 digits of `x` < 10^8 as one BCD byte each, the first in the most
/// significant byte (Xiang JunBo's three steps: base 10⁴, 10², 10).
#[inline]
fn bcd8(x: u64) -> u64 {
    let abcd_efgh = x + ((1 << 32) - 10_000) * ((x * (((1 << 40) / 10_000) + 1)) >> 40);
    let ab_cd_ef_gh = abcd_efgh + ((1 << 16) - 100) * (((abcd_efgh * ((1 << 19) / 100 + 1)) >> 19) & 0x7f_0000_007f);
    ab_cd_ef_gh + ((1 << 8) - 10) * (((ab_cd_ef_gh * ((1 << 10) / 10 + 1)) >> 10) & 0x000f_000f_000f_000f)
}

/// Digits in a BCD word of [`bcd8`] up to its last non-zero one.
#[inline]
fn bcd_len(bcd: u64) -> usize {
    8 - (bcd.trailing_zeros() / 8) as usize
}

const ZEROS: u64 = 0x3030_3030_3030_3030;

/// Writes `v` at the start of `cell` as `{}` would (the CSV's text: see
/// the module), returns its length in bytes.
#[inline(always)]
pub(super) fn write(cell: &mut [u8; CELL], v: f64) -> usize {
    let bits = v.to_bits();
    let raw_exp = ((bits >> SIG_BITS) & EXP_MASK) as i32;
    let bin_sig = bits & (IMPLICIT_BIT - 1);
    let negative = bits >> 63 != 0;
    let decimal = if raw_exp == EXP_MASK as i32 {
        return write_special(cell, v);
    } else if raw_exp != 0 {
        to_decimal(bin_sig | IMPLICIT_BIT, raw_exp, bin_sig != 0)
    } else if bin_sig == 0 {
        cell[..2].copy_from_slice(if negative { b"-0" } else { b"0\0" });
        return 1 + usize::from(negative);
    } else {
        subnormal(bin_sig)
    };
    let Some(d) = decimal else {
        return write_fallback(cell, v);
    };
    let has_extra_digit = d.sig >= THRESHOLD;
    let dec_exp = d.exp + 15 + i32::from(has_extra_digit);

    // The 16 digits of `sig` (15 with a leading 0), the last digit, then
    // zeros: the digits of the value start at `start`.
    let (hi, lo) = (d.sig / 100_000_000, d.sig % 100_000_000);
    let (hi, lo) = (bcd8(hi), bcd8(lo));
    let mut digits = [b'0'; 48];
    digits[..8].copy_from_slice(&(hi + ZEROS).to_be_bytes());
    digits[8..16].copy_from_slice(&(lo + ZEROS).to_be_bytes());
    let start = usize::from(!has_extra_digit);
    let end = if d.has_last_digit {
        digits[16] = b'0' + d.last_digit;
        17
    } else if lo != 0 {
        8 + bcd_len(lo)
    } else {
        bcd_len(hi)
    };
    let len = end.saturating_sub(start);

    cell[0] = b'-';
    let at = usize::from(negative);
    if !FIXED_DEC_EXP.contains(&dec_exp) {
        return at + write_wide(&mut cell[at..], &digits[start..end], dec_exp + 1);
    }
    // Digits before the decimal point (-4 ..= 16).
    let point = dec_exp + 1;
    let from = &digits[start..];
    if point as usize >= len && point > 0 {
        // An integer: its digits, then zeros, as many as the point says.
        cell[at..at + 16].copy_from_slice(&from[..16]);
        at + point as usize
    } else if point > 0 {
        let point = point as usize;
        cell[at..at + 16].copy_from_slice(&from[..16]);
        cell[at + point] = b'.';
        cell[at + point + 1..at + point + 18].copy_from_slice(&from[point..point + 17]);
        at + len + 1
    } else {
        let zeros = (-point) as usize & 7;
        cell[at..at + 8].copy_from_slice(b"0.000000");
        cell[at + 2 + zeros..at + 2 + zeros + 17].copy_from_slice(&from[..17]);
        at + 2 + zeros + len
    }
}

/// zmij's subnormal case: the digits of a value below 2^-1022, normalised
/// to a 16-digit significand.
#[cold]
fn subnormal(bin_sig: u64) -> Option<Decimal> {
    let d = to_decimal(bin_sig, 1, true)?;
    let mut sig = d.sig * 10 + if d.has_last_digit { u64::from(d.last_digit) } else { 0 };
    let mut exp = d.exp;
    while sig < THRESHOLD {
        sig *= 10;
        exp -= 1;
    }
    let last_digit = (sig % 10) as u8;
    Some(Decimal { sig: sig / 10, exp, last_digit, has_last_digit: last_digit != 0 })
}

/// The digits of a value outside 1e-5 … 1e16 (zmij wrote an exponent):
/// without their trailing zeros, laid out around `point` (the digits
/// before the decimal point) with as many zeros as it takes.
#[cold]
fn write_wide(cell: &mut [u8], digits: &[u8], point: i32) -> usize {
    let mut digits = digits;
    while let Some((&b'0', rest)) = digits.split_last() {
        digits = rest;
    }
    let n = digits.len();
    if n == 0 {
        cell[0] = b'0';
        1
    } else if point <= 0 {
        let zeros = (-point) as usize;
        cell[..2].copy_from_slice(b"0.");
        cell[2..2 + zeros].fill(b'0');
        cell[2 + zeros..2 + zeros + n].copy_from_slice(digits);
        2 + zeros + n
    } else if point as usize >= n {
        let point = point as usize;
        cell[..n].copy_from_slice(digits);
        cell[n..point].fill(b'0');
        point
    } else {
        let point = point as usize;
        cell[..point].copy_from_slice(&digits[..point]);
        cell[point] = b'.';
        cell[point + 1..n + 1].copy_from_slice(&digits[point..]);
        n + 1
    }
}

/// NaN, inf or -inf, as `{}` writes them.
#[cold]
fn write_special(cell: &mut [u8; CELL], v: f64) -> usize {
    let text: &[u8] = if v.is_nan() {
        b"NaN"
    } else if v > 0.0 {
        b"inf"
    } else {
        b"-inf"
    };
    cell[..text.len()].copy_from_slice(text);
    text.len()
}

/// `{}` itself, were the table ever short of a power (it is not).
#[cold]
fn write_fallback(cell: &mut [u8; CELL], v: f64) -> usize {
    use std::io::Write;
    let mut rest = &mut cell[..];
    let before = rest.len();
    let _ = write!(rest, "{v}");
    before - rest.len()
}
