#pragma once

//! Prints the OTG planner's time per synchronised 5-joint plan over the Ruckig reference
//! file (median, p99, p99.9), for rest-to-rest cases and for moving or through cases.
void benchOtg();
