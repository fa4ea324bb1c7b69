//! Theory files (placeholder, filled in next).
