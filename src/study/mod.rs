//! Studies: how each way of getting a number trades time for correct digits, and where it breaks.

pub mod speed_accuracy;
