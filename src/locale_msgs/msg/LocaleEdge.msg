# A relation between two locales.
string from
string to
string kind                    # "corridor" (two doors along a corridor) or "entered_through" (room -> door)
string direction               # corridor: where `to` lies from `from` (east, north, west, south); else empty
float64 distance               # m between the frames' origins
