#pragma once
// The largest value of a function and where it occurs: the one result type of every peak
// search (trajectory metrics, motion peaks, the golden-section search the IK shares).

namespace spoonbot {

struct Peak
{
    double value = 0.0; //!< largest value found, unit of the quantity
    //! Where it occurs: [s] for a motion (the first of a plateau, approximately), the
    //! search's own argument for other functions.
    double tS = 0.0;
};

} // namespace spoonbot
