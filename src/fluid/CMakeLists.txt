# filled in by the fluid work
