import os
import sys

# the Pinocchio oracle helper lives beside the multibody tests
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "multibody"))
