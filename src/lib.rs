//! normal-rtl
pub mod arith;
pub mod blocks;
pub mod ip;
pub mod reference;
pub mod thesis;
pub mod unit;
