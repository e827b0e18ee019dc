"""Drawing: every module that imports cv2 lives here."""
