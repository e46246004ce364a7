//! Identity checks as data, used by `verify`, the tests and the fuzz targets.
