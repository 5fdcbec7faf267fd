format: mllm-search.scenario/1
id: hospital-none-08
title: A husband meeting the doctor about his wife's test results
environment: hospital
schedule_type: none
start_time: "15:40"
time_limit_min: 45
robot_start: {region: patient_rooms_west}
query: >-
  Find Mr. Daniel Ortiz, a visitor in a grey hoodie with a baseball cap, who came to discuss his
  wife's test results with Dr. Nadia Ivanova, and give him the parking voucher he asked for.
target:
  name: Daniel Ortiz
  appearance: {role: visitor, clothing: grey hoodie, accessories: [baseball cap]}
  itinerary:
    - {region: main_lobby, from: "15:18", to: "15:27", activity: signing in, near: reception desk}
    - {region: doctors_offices, from: "15:30", to: "16:05", activity: meeting Dr. Ivanova, near: chair}
    - {region: patient_rooms_east, from: "16:10", to: "17:00", activity: visiting his wife, near: bed}
database:
  - "Doctors' Offices bookings: 15:30-16:00 Dr. Nadia Ivanova with the family of patient Carmen Ortiz (west office)."
  - "Visitor log 15:20: Daniel Ortiz signed in at reception, visiting Carmen Ortiz (Patient Rooms (East), bed 1)."
  - "Doctors' Offices east office: free this afternoon."
  - "Main Lobby: parking vouchers are issued at the nurses' station."
distractors:
  - name: Mr. Kevin Lam
    appearance: {role: visitor, clothing: grey hoodie}
    itinerary:
      - {region: main_lobby, from: "15:00", to: "16:30", activity: waiting, near: chair}
  - name: Dr. Nadia Ivanova
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope, glasses]}
    itinerary:
      - {region: doctors_offices, from: "15:00", to: "16:15", activity: family meeting, near: desk}
  - name: Carmen Ortiz
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband]}
    itinerary:
      - {region: patient_rooms_east, from: "08:00", to: "18:00", activity: resting, near: bed}
rationale: >-
  No schedule. The 15:30-16:00 office booking with Dr. Ivanova and the 15:20 sign-in place him in
  the Doctors' Offices; after the meeting he goes to his wife in Patient Rooms (East), the second
  candidate, with the Main Lobby third. Kevin Lam in the lobby is a look-alike in a grey hoodie
  without a cap.
