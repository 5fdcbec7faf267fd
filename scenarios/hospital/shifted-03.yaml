format: mllm-search.scenario/1
id: hospital-shifted-03
title: Staff Lounge closed after a water leak; Dr. Marin takes her coffee in the Main Lobby
environment: hospital
schedule_type: shifted
start_time: "10:30"
time_limit_min: 45
robot_start: {region: patient_rooms_west}
query: >-
  Find Dr. Sofia Marin, a doctor in a white coat with a stethoscope and a red lanyard, and give
  her the consent form for her 11:00 clinic patient.
target:
  name: Dr. Sofia Marin
  appearance: {role: doctor, clothing: white coat, accessories: [stethoscope, red lanyard]}
  itinerary:
    - {region: patient_ward, from: "08:00", to: "10:12", activity: ward round, near: bed}
    - {region: main_lobby, from: "10:18", to: "10:45", activity: coffee break by the vending machines, near: vending machine}
    - {region: exam_rooms, from: "10:48", to: "12:30", activity: clinic, near: bed}
user_schedule:
  - "08:00-10:15 ward round in the Patient Ward"
  - "10:15-10:45 coffee break in the Staff Lounge"
  - "10:45-12:30 outpatient clinic in the Exam Rooms"
database:
  - "Facilities 09:40: Staff Lounge closed 10:00-11:30 for drying and deep cleaning after a water leak; staff are asked to use the Main Lobby seating and vending machines for breaks."
  - "Reception 10:20: Dr. Sofia Marin asked to be called at the Main Lobby vending machines if her clinic needs her before 10:45."
  - "Exam Rooms: Dr. Marin's clinic starts 10:45 as planned; first patient at 11:00."
  - "Main Lobby: flu vaccination posters to be put up on Monday."
distractors:
  - name: Dr. Tomas Reyes
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope]}
    itinerary:
      - {region: main_lobby, from: "10:00", to: "11:00", activity: talking to a family at the nurses' station, near: reception desk}
  - name: Cleaner Mehmet Aydin
    appearance: {role: cleaner, clothing: grey uniform, accessories: [yellow gloves]}
    itinerary:
      - {region: staff_lounge, from: "10:00", to: "11:30", activity: deep cleaning after the leak, near: sofa}
  - name: visitor
    appearance: {role: visitor, clothing: blue parka, accessories: [red scarf]}
    itinerary:
      - {region: main_lobby, from: "10:05", to: "11:10", activity: waiting, near: chair}
rationale: >-
  The schedule says coffee break in the Staff Lounge at 10:30, but the lounge is closed after the
  leak and reception logged Dr. Marin at the Main Lobby vending machines; at 10:45 she goes on to
  her clinic in the Exam Rooms, as the schedule and the clinic entry say. Dr. Reyes in the lobby
  wears the same coat and stethoscope but no red lanyard.
