// SPDX-License-Identifier: BSD-3-Clause
void sinew_bad_layer_empty() {}
