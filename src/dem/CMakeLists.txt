# filled in by the dem work
