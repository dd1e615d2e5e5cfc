//! normal-rtl
