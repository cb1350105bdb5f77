"""Teleoperators: the scripted legible demonstrator and (later) the browser panel."""
