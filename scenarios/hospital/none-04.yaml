format: mllm-search.scenario/1
id: hospital-none-04
title: A newly admitted accident patient under observation
environment: hospital
schedule_type: none
start_time: "14:15"
time_limit_min: 45
robot_start: {region: staff_lounge}
query: >-
  Find the patient Li Wei, a man in a hospital gown with a neck brace and a wristband, and bring
  him the glasses his daughter left at reception.
target:
  name: Li Wei
  appearance: {role: patient, clothing: hospital gown, accessories: [neck brace, wristband]}
  itinerary:
    - {region: patient_ward, from: "13:30", to: "16:00", activity: observation in bed 2, near: bed}
database:
  - "EHR Li Wei: admitted 12:30 after a car accident, whiplash; 24 h observation; bed assigned: Patient Ward, bed 2."
  - "EHR Li Wei: CT scan of the neck done 13:10 in the X-ray room; next scan tomorrow 09:00."
  - "Patient Ward: quiet time 14:00-15:00; visitors wait in the Main Lobby."
  - "Visitor log 13:50: Ms. Mei Wei (daughter of Li Wei) left a glasses case at reception."
  - "Staff Lounge: dishwasher running 14:00-15:00."
distractors:
  - name: Mr. Arthur Bell
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband]}
    itinerary:
      - {region: patient_ward, from: "06:00", to: "18:00", activity: resting in bed 3, near: bed}
  - name: Ms. Mei Wei
    appearance: {role: visitor, clothing: blue denim jacket, accessories: [backpack]}
    itinerary:
      - {region: main_lobby, from: "13:45", to: "15:05", activity: waiting for quiet time to end, near: chair}
  - name: Nurse Joan Pike
    appearance: {role: nurse, clothing: blue scrubs, accessories: [glasses]}
    itinerary:
      - {region: patient_ward, from: "12:00", to: "19:00", activity: ward nurse, near: monitor}
rationale: >-
  No schedule. The EHR assigns Li Wei to Patient Ward bed 2 for observation and his CT scan is
  already done, so the Patient Ward is by far the most likely region (the X-ray room in the
  Operating Room area and the Exam Rooms are the unlikely alternatives). The robot starts next
  door in the Staff Lounge. Arthur Bell is a look-alike patient without a neck brace.
