"""tiltwing.aero"""
