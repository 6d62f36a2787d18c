"""Phase 2 flown online: the closed-loop flight with a camera (SPEC §19)."""
