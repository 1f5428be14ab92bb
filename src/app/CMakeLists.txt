# filled in by the scene/app work
