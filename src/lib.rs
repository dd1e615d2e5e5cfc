//! normal-rtl
pub mod arith;
pub mod blocks;
pub mod cli;
pub mod cloud;
pub mod generate;
pub mod io;
pub mod ip;
pub mod norm;
pub mod picture;
pub mod reference;
pub mod report;
pub mod thesis;
pub mod trace;
pub mod unit;
pub mod vectors;
