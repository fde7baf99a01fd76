//! plant FMU adapter
