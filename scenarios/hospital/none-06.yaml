format: mllm-search.scenario/1
id: hospital-none-06
title: A missing antibiotic dose for the nurse on the afternoon medication round
environment: hospital
schedule_type: none
start_time: "16:45"
time_limit_min: 45
robot_start: {region: operating_room}
query: >-
  Find Nurse Kwame Mensah, who is doing the afternoon medication round, a nurse in green scrubs
  with a face mask and a wristwatch, and give him the missing antibiotic dose.
target:
  name: Nurse Kwame Mensah
  appearance: {role: nurse, clothing: green scrubs, accessories: [face mask, wristwatch]}
  itinerary:
    - {region: patient_rooms_west, from: "16:00", to: "16:26", activity: medication round, near: medical cart}
    - {region: patient_rooms_east, from: "16:30", to: "16:58", activity: medication round, near: bed}
    - {region: patient_ward, from: "17:03", to: "17:40", activity: medication round, near: medical cart}
database:
  - "Afternoon medication round order: Patient Rooms (West) 16:00, Patient Rooms (East) 16:30, Patient Ward 17:00."
  - "Nurse roster: Nurse Kwame Mensah is the medication nurse for the afternoon shift."
  - "Pharmacy 16:35: one antibiotic dose for Patient Rooms (East) bed 1 was missing from the cart."
  - "Recovery Ward: all beds occupied."
distractors:
  - name: Nurse Lucas Brandt
    appearance: {role: nurse, clothing: green scrubs, accessories: [wristwatch]}
    itinerary:
      - {region: patient_rooms_west, from: "15:00", to: "18:00", activity: ward nurse, near: bed}
  - name: Nurse Joan Pike
    appearance: {role: nurse, clothing: blue scrubs, accessories: [glasses]}
    itinerary:
      - {region: patient_ward, from: "15:00", to: "19:00", activity: ward nurse, near: bed}
  - name: Mrs. Elsa Berg
    appearance: {role: patient, clothing: hospital gown, accessories: [bandaged leg]}
    itinerary:
      - {region: patient_rooms_east, from: "08:00", to: "19:00", activity: resting, near: curtain}
rationale: >-
  No schedule. The roster names Nurse Mensah as the afternoon medication nurse and the round
  order puts him in Patient Rooms (East) from 16:30; the pharmacy note about the missing dose
  for that room fits. Candidates: Patient Rooms (East) (most likely), the Patient Ward (next, at
  17:00, where he goes during the search) and Patient Rooms (West) (already done). Lucas Brandt
  is a look-alike nurse without a mask.
