//! HDL test vectors.
