"""Checks shared by the result-file checkers."""
import os
import re


def check_xdmf_references(h5, result, check):
    """The XDMF side file of `result` exists and every dataset it refers to is in the HDF5 file."""
    xdmf = os.path.splitext(result)[0] + ".xdmf"
    check(os.path.exists(xdmf), "XDMF file exists")
    if os.path.exists(xdmf):
        for ref in re.findall(r"\.h5:(/[^<]+)<", open(xdmf).read()):
            check(ref in h5, "XDMF reference %s exists" % ref)
