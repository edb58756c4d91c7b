//! Robot pose conventions ↔ rigid transforms (placeholder; being written).
