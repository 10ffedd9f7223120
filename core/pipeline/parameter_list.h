// The registry's entries (parameter_list.cpp), made once by Parameters() (parameters.h).
#pragma once

#include <vector>

#include "pipeline/parameters.h"

namespace ringcal::pipeline {

std::vector<Parameter> MakeParameterList();

}  // namespace ringcal::pipeline
