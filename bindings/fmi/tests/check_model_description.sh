#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# xmllint: well-formed; then the FMI 2.0 rules of check_model_description.py.
set -eu
"$1" --noout "$4"
"$2" "$3" "$4"
