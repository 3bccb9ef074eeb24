# Published by the HIMM mapper at its status rate.
Header header
bool scanning                   # readings are being inserted (the Scan toggle)
string locale_frame             # frame the grids are fixed in
SensorStatus[] sensors
