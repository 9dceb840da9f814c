"""tiltwing.inflow"""
