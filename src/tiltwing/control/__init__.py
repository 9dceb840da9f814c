"""tiltwing.control"""
