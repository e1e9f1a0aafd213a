#pragma once
/// The settings structs declare their plan options by X-macro lists, X(type, name, default, row,
/// label, doc), which the options table (plan_options.cpp) also makes its rows of.

// A settings field of an options row: its type, name and default.
#define DUALARM_SETTINGS_FIELD(type, name, value, ...) type name = value;
